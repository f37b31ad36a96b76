# Tests of ompl_dirt_worlds (label cli), included by tests/CMakeLists.txt: its usage errors, and a suite of hard
# worlds written, read back and planned on (tests/cli/WorldsRun.sh).
if(NOT TARGET ompl_dirt_worlds)
    return()
endif()

function(ompl_dirt_worlds_usage_test name error)
    cmake_parse_arguments(PARSE_ARGV 2 test "" "SETUP" "ARGS")
    ompl_dirt_usage_test(cli_worlds_${name} ompl_dirt_worlds "${error}" SETUP "${test_SETUP}" DEFINE FILE=text.txt
                         ARGS ${test_ARGS})
endfunction()

ompl_dirt_worlds_usage_test(no_arguments "--out DIR is required" ARGS)
ompl_dirt_worlds_usage_test(no_worlds "--worlds A:B is required" ARGS --out w)
ompl_dirt_worlds_usage_test(empty_range "--worlds: empty range '3:3'" ARGS --out w --worlds 3:3)
ompl_dirt_worlds_usage_test(too_many "--worlds: '0:100001' holds more than 100000 worlds"
                            ARGS --out w --worlds 0:100001)
ompl_dirt_worlds_usage_test(bad_range "--worlds: '0-4' is not a range" ARGS --out w --worlds 0-4)
ompl_dirt_worlds_usage_test(bad_family "--family: 'medium' is not scattered or hard"
                            ARGS --out w --worlds 0:1 --family medium)
ompl_dirt_worlds_usage_test(passable_hard "--passable goes with the scattered family"
                            ARGS --out w --worlds 0:1 --family hard --passable)
ompl_dirt_worlds_usage_test(bad_coverage "--coverage: '0.95'" ARGS --out w --worlds 0:1 --coverage 0.95)
ompl_dirt_worlds_usage_test(zero_coverage "--coverage: '0'" ARGS --out w --worlds 0:1 --coverage 0)
ompl_dirt_worlds_usage_test(out_is_a_file "--out: 'text\\.txt' exists and is not a directory" SETUP text_file
                            ARGS --out text.txt --worlds 0:1)

add_test(NAME cli_worlds_hard_suite
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/WorldsRun.sh ${CMAKE_CURRENT_BINARY_DIR}/cli/worlds_hard_suite
                 $<TARGET_FILE:ompl_dirt_worlds> $<TARGET_FILE:ompl_dirt_plan>)
set_tests_properties(cli_worlds_hard_suite PROPERTIES LABELS cli TIMEOUT 120)
