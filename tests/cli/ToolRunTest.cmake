# ompl_dirt_tool_run_test(<test name> <tool target> LABEL <label> OUTPUT <stdout regex> ARGS <arg>...): a test that
# runs the tool with ARGS in its own directory under the build tree, emptied first, and expects exit code 0 and a
# stdout matching the regex (RunCli.cmake, which the tests of ompl_dirt_plan use too). Timeout 120 s.
set(ompl_dirt_run_cli_script ${CMAKE_CURRENT_LIST_DIR}/RunCli.cmake)
function(ompl_dirt_tool_run_test name target)
    cmake_parse_arguments(PARSE_ARGV 2 test "" "LABEL;OUTPUT" "ARGS")
    string(REPLACE ";" "|" joined_args "${test_ARGS}")
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${target}> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name}
                     -DEXPECT_EXIT=0 "-DARGS=${joined_args}" "-DEXPECT_OUTPUT=${test_OUTPUT}"
                     -P ${ompl_dirt_run_cli_script})
    set_tests_properties(${name} PROPERTIES LABELS ${test_LABEL} TIMEOUT 120)
endfunction()
