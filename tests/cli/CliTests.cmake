# Tests of the ompl_dirt_plan command-line tool (label: cli), included by tests/CMakeLists.txt.
# Each test runs the built tool through RunCli.cmake in its own directory under the build tree.

set(ompl_dirt_cli_runner ${CMAKE_CURRENT_LIST_DIR}/RunCli.cmake)

# ompl_dirt_cli_test(<name> EXIT <code> [ARGS <arg>...] [ERROR <regex>] [OUTPUT <regex>] [MALFORMED_WORLD <file>]
#                    [SVG <file>] [REPRODUCIBLE] [TIMEOUT <s>])
# ERROR/OUTPUT: regexes stderr/stdout must match; SVG: a file the run must write, an SVG document;
# REPRODUCIBLE: a second run must print the same (planning time aside).
function(ompl_dirt_cli_test name)
    cmake_parse_arguments(PARSE_ARGV 1 test "REPRODUCIBLE" "EXIT;ERROR;OUTPUT;MALFORMED_WORLD;SVG;TIMEOUT" "ARGS")
    string(REPLACE ";" "|" joined_args "${test_ARGS}")
    set(definitions -DTOOL=$<TARGET_FILE:ompl_dirt_plan> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name}
                    -DEXPECT_EXIT=${test_EXIT} "-DARGS=${joined_args}")
    foreach(option ERROR OUTPUT MALFORMED_WORLD SVG)
        if(DEFINED test_${option})
            set(variable ${option})
            if(option STREQUAL "ERROR" OR option STREQUAL "OUTPUT" OR option STREQUAL "SVG")
                set(variable EXPECT_${option})
            endif()
            list(APPEND definitions "-D${variable}=${test_${option}}")
        endif()
    endforeach()
    if(test_REPRODUCIBLE)
        list(APPEND definitions -DEXPECT_REPRODUCIBLE=ON)
    endif()
    if(NOT DEFINED test_TIMEOUT)
        set(test_TIMEOUT 60)
    endif()
    add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${definitions} -P ${ompl_dirt_cli_runner})
    set_tests_properties(cli_${name} PROPERTIES LABELS cli TIMEOUT ${test_TIMEOUT})
endfunction()

# Bad command lines: exit code 2 and one line on stderr.
ompl_dirt_cli_test(unknown_flag EXIT 2 ARGS --no-such-flag ERROR "no-such-flag")
ompl_dirt_cli_test(bad_seed EXIT 2 ARGS --seed abc ERROR "--seed")
ompl_dirt_cli_test(negative_seed EXIT 2 ARGS --seed -5 ERROR "--seed")
ompl_dirt_cli_test(unknown_planner EXIT 2 ARGS --planner no_such_planner ERROR "no_such_planner")
ompl_dirt_cli_test(negative_time EXIT 2 ARGS --time -1 ERROR "--time")
ompl_dirt_cli_test(time_and_iterations EXIT 2 ARGS --time 1 --iterations 100 ERROR "--time and --iterations")
ompl_dirt_cli_test(missing_world_file EXIT 2 ARGS --world no_such_file.world ERROR "no_such_file.world")
ompl_dirt_cli_test(malformed_world_file EXIT 2 ARGS --world broken.world MALFORMED_WORLD broken.world
                   ERROR "broken.world:3: 'bounds'")

# Help: exit 0, documents the defaults.
ompl_dirt_cli_test(help EXIT 0 ARGS --help OUTPUT "Usage: ompl_dirt_plan.*greedy_plan.svg.*--iterations.*Exit status")

# Real plans: the shipped worlds, fixed seeds and iteration budgets. Exact solution, picture written.
ompl_dirt_cli_test(plan_greedy_sst EXIT 0 REPRODUCIBLE
                   ARGS --world ${PROJECT_SOURCE_DIR}/worlds/greedy.world --planner sst --seed 3 --iterations 20000
                        --svg out.svg --quiet
                   OUTPUT "status: +EXACT_SOLUTION.*path check: +passed" SVG out.svg)
ompl_dirt_cli_test(plan_explore_dirt EXIT 0 REPRODUCIBLE
                   ARGS --world ${PROJECT_SOURCE_DIR}/worlds/explore.world --planner dirt --seed 2 --iterations 20000
                        --svg out.svg --quiet
                   OUTPUT "planner: +DIRT.*status: +EXACT_SOLUTION.*path check: +passed.*first solution: iteration"
                   SVG out.svg)

# Iteration budgets: RRT adds at most one vertex per loop iteration, so 20 iterations leave at most 21 vertices
# (start included), far from the goal; 300 SST iterations cannot get out of the Explore trap and to the goal
# either. Seeded, both runs are reproducible.
ompl_dirt_cli_test(iteration_budget EXIT 1 REPRODUCIBLE
                   ARGS --world Greedy --planner rrt --seed 7 --iterations 20 --quiet
                   OUTPUT "budget: +20 iterations.*status: +APPROXIMATE_SOLUTION.*tree size: +([1-9]|1[0-9]|2[01]) vert")
ompl_dirt_cli_test(iteration_budget_sst_explore EXIT 1 REPRODUCIBLE
                   ARGS --world Explore --planner sst --seed 5 --iterations 300 --integrator euler --max-steps 30
                        --quiet
                   OUTPUT "world: +Explore.*budget: +300 iterations")
