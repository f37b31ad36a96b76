# Tests of the ompl_dirt_plan command-line tool and of the code the tools share (label: cli), included by
# tests/CMakeLists.txt. Each tool test runs the built tool through RunCli.cmake in its own directory under the
# build tree.

# tools/common, unit by unit (gtest): --param parsing and checking, the --path table, the progress display, --shard.
add_executable(ompl_dirt_cli_unit_tests ${PROJECT_SOURCE_DIR}/tools/common/tests/PlannerParametersTest.cpp
                                       ${PROJECT_SOURCE_DIR}/tools/common/tests/ProgressTest.cpp
                                       ${PROJECT_SOURCE_DIR}/tools/common/tests/ShardTest.cpp)
target_link_libraries(ompl_dirt_cli_unit_tests PRIVATE ompl_dirt_cli GTest::gtest GTest::gtest_main)
target_compile_options(ompl_dirt_cli_unit_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(ompl_dirt_cli_unit_tests TEST_PREFIX cli_ DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

set(ompl_dirt_cli_runner ${CMAKE_CURRENT_LIST_DIR}/RunCli.cmake)

# xml.etree checks the --tree files when there is a Python; the tests do without one.
find_package(Python3 COMPONENTS Interpreter QUIET)

# ompl_dirt_cli_test(<name> EXIT <code> [ARGS <arg>...] [ERROR <regex>] [OUTPUT <regex>] [MALFORMED_WORLD <file>]
#                    [SVG <file>] [PATH <file>] [GRAPHML <file>] [REPRODUCIBLE] [TIMEOUT <s>])
# ERROR/OUTPUT: regexes stderr/stdout must match; SVG: a file the run must write, an SVG document; PATH, GRAPHML:
# files the run must write, a --path table and a --tree GraphML document (RunCli.cmake says what is checked);
# REPRODUCIBLE: a second run must print the same (planning time aside). EXIT 2 makes it an ompl_dirt_usage_test(),
# MALFORMED_WORLD <file> giving it a world file with a bad 'bounds' line.
function(ompl_dirt_cli_test name)
    cmake_parse_arguments(PARSE_ARGV 1 test "REPRODUCIBLE" "EXIT;ERROR;OUTPUT;MALFORMED_WORLD;SVG;PATH;GRAPHML;TIMEOUT"
                          "ARGS")
    if(test_EXIT STREQUAL "2")
        # A usage error: the same test as every tool's, which checks stderr alone.
        foreach(option OUTPUT SVG PATH GRAPHML TIMEOUT)
            if(DEFINED test_${option})
                message(FATAL_ERROR
                        "ompl_dirt_cli_test(${name}): EXIT 2 takes ERROR and MALFORMED_WORLD, not ${option}")
            endif()
        endforeach()
        if(test_REPRODUCIBLE)
            message(FATAL_ERROR "ompl_dirt_cli_test(${name}): EXIT 2 does not take REPRODUCIBLE")
        endif()
        set(setup "")
        if(DEFINED test_MALFORMED_WORLD)
            set(setup SETUP malformed_world DEFINE FILE=${test_MALFORMED_WORLD})
        endif()
        ompl_dirt_usage_test(cli_${name} ompl_dirt_plan "${test_ERROR}" ${setup} ARGS ${test_ARGS})
        return()
    endif()
    string(REPLACE ";" "|" joined_args "${test_ARGS}")
    set(definitions -DTOOL=$<TARGET_FILE:ompl_dirt_plan> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name}
                    -DEXPECT_EXIT=${test_EXIT} "-DARGS=${joined_args}")
    foreach(option ERROR OUTPUT SVG PATH GRAPHML)
        if(DEFINED test_${option})
            list(APPEND definitions "-DEXPECT_${option}=${test_${option}}")
        endif()
    endforeach()
    if(DEFINED test_GRAPHML AND Python3_EXECUTABLE)
        list(APPEND definitions -DPYTHON3=${Python3_EXECUTABLE})
    endif()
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
# A word holding a placeholder of program_options' messages (found by fuzz_plan_flags: it used to hang).
ompl_dirt_cli_test(placeholder_in_unknown_flag EXIT 2 ARGS -%original_token%
                   ERROR "unrecognised option '-%original_token%'")
ompl_dirt_cli_test(bad_seed EXIT 2 ARGS --seed abc ERROR "--seed")
ompl_dirt_cli_test(negative_seed EXIT 2 ARGS --seed -5 ERROR "--seed")
ompl_dirt_cli_test(unknown_planner EXIT 2 ARGS --planner no_such_planner ERROR "no_such_planner")
ompl_dirt_cli_test(negative_time EXIT 2 ARGS --time -1 ERROR "--time")
ompl_dirt_cli_test(time_and_iterations EXIT 2 ARGS --time 1 --iterations 100 ERROR "--time and --iterations")
ompl_dirt_cli_test(missing_world_file EXIT 2 ARGS --world no_such_file.world ERROR "no_such_file.world")
ompl_dirt_cli_test(malformed_world_file EXIT 2 ARGS --world broken.world MALFORMED_WORLD broken.world
                   ERROR "broken.world:3: 'bounds'")
# A map loads as a world, but has no start pose of its own.
ompl_dirt_cli_test(map_without_start EXIT 2 ARGS --world ${PROJECT_SOURCE_DIR}/maps/depot.yaml
                   ERROR "depot: the world has no start pose; give one")

# Help: exit 0, documents the defaults.
ompl_dirt_cli_test(help EXIT 0 ARGS --help
                   OUTPUT "Usage: ompl_dirt_plan.*greedy_plan.svg.*--iterations.*--path.*--tree.*--param.*Exit status")

# Real plans: the shipped worlds, fixed seeds and iteration budgets. Exact solution, picture written.
ompl_dirt_cli_test(plan_greedy_sst EXIT 0 REPRODUCIBLE
                   ARGS --world ${PROJECT_SOURCE_DIR}/worlds/greedy.world --planner sst --seed 3 --iterations 20000
                        --svg out.svg --quiet
                   OUTPUT "status: +EXACT_SOLUTION.*path check: +passed" SVG out.svg)
ompl_dirt_cli_test(plan_greedy_sst_ompl EXIT 0 REPRODUCIBLE
                   ARGS --world Greedy --planner sst-ompl --seed 3 --iterations 20000 --quiet
                   OUTPUT "planner: +SST-OMPL.*status: +EXACT_SOLUTION.*path check: +passed")
ompl_dirt_cli_test(plan_explore_dirt EXIT 0 REPRODUCIBLE
                   ARGS --world ${PROJECT_SOURCE_DIR}/worlds/explore.world --planner dirt --seed 2 --iterations 20000
                        --svg out.svg --quiet
                   OUTPUT "planner: +DIRT.*status: +EXACT_SOLUTION.*path check: +passed.*first solution iterations: [1-9]"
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

# --param NAME=VALUE through the chosen planner's ParamSet, before its setup: applied and reported as the planner
# reads them back ("pruning=false" is "pruning=0"); the bare and the qualified name are the same.
ompl_dirt_cli_test(param_dirt EXIT 0 REPRODUCIBLE
                   ARGS --param blossom_number=10 --param pruning=0 --iterations 2000 --seed 1 --quiet
                   OUTPUT "planner: +DIRT-Random\nparameters: +blossom_number=10, pruning=0\n.*status: +EXACT_SOLUTION")
ompl_dirt_cli_test(param_qualified EXIT 0
                   ARGS --param dirt.pruning=false --param dirt.goal_bias=0.05 --iterations 2000 --seed 1 --quiet
                   OUTPUT "parameters: +pruning=0, goal_bias=0.05\n")
ompl_dirt_cli_test(param_rrt EXIT 1
                   ARGS --planner rrt --param intermediate_states=true --param rrt.goal_bias=0.2 --iterations 50
                        --seed 1 --quiet
                   OUTPUT "planner: +RRT\nparameters: +intermediate_states=1, goal_bias=0.2\n")
ompl_dirt_cli_test(param_sst EXIT 1
                   ARGS --planner sst --param selection_radius=0.5 --param sst.pruning_radius=0.05 --iterations 50
                        --seed 1 --quiet
                   OUTPUT "planner: +SST\nparameters: +selection_radius=0.5, pruning_radius=0.05\n")
# Bad --param values: exit 2 and one line naming the parameter; an unknown name lists the planner's names.
# The names DIRT declares, in ParamSet (alphabetical) order, without maneuver_sampler and max_iterations (--sampler's
# and --iterations'); others may come between them.
string(CONCAT dirt_parameters "([a-z_]+, )*blossom_number, ([a-z_]+, )*cheapest_selection, ([a-z_]+, )*goal_bias, "
                              "goal_pruning_exemption, ([a-z_]+, )*informed_sampling, ([a-z_]+, )*pruning(, [a-z_]+)*")
ompl_dirt_cli_test(param_unknown_name EXIT 2 ARGS --param nosuch=1
                   ERROR "--param: unknown parameter 'nosuch' for DIRT \\(valid: ${dirt_parameters}\\)\n")
ompl_dirt_cli_test(param_unknown_name_rrt EXIT 2 ARGS --planner rrt --param selection_radius=1
                   ERROR "unknown parameter 'selection_radius' for RRT \\(valid: goal_bias, intermediate_states\\)")
ompl_dirt_cli_test(param_bad_bool EXIT 2 ARGS --param pruning=maybe
                   ERROR "--param: DIRT's pruning: 'maybe' is not 0, 1, true or false")
ompl_dirt_cli_test(param_rejected_by_setter EXIT 2 ARGS --param blossom_number=0
                   ERROR "--param: DIRT's blossom_number: '0' is rejected \\(.*blossom_number")
ompl_dirt_cli_test(param_negative_unsigned EXIT 2 ARGS --param blossom_number=-3
                   ERROR "blossom_number: '-3' is not an integer from 0 to 4294967295")
ompl_dirt_cli_test(param_not_a_number EXIT 2 ARGS --planner sst --param goal_bias=0.1x
                   ERROR "SST's goal_bias: '0.1x' is not a finite number")
ompl_dirt_cli_test(param_without_equals EXIT 2 ARGS --param blossom_number
                   ERROR "--param: 'blossom_number' is not NAME=VALUE")
ompl_dirt_cli_test(param_other_planner EXIT 2 ARGS --planner dirt --param sst.goal_bias=0.1
                   ERROR "'sst\\.goal_bias=0\\.1' is for sst, but --planner runs dirt")
ompl_dirt_cli_test(param_sampler_is_a_flag EXIT 2 ARGS --param maneuver_sampler=curated
                   ERROR "DIRT's maneuver_sampler is set by the sampler option")

# --path and --tree: the solution as a table, the planner data as GraphML; an approximate solution is written too.
ompl_dirt_cli_test(path_and_tree EXIT 0
                   ARGS --world Greedy --planner dirt --seed 1 --iterations 2000 --quiet --path path.txt
                        --tree tree.graphml
                   OUTPUT "path: +path.txt \\([0-9]+ states\\)\ntree: +tree.graphml \\([0-9]+ vertices, [0-9]+ edges"
                   PATH path.txt GRAPHML tree.graphml)
ompl_dirt_cli_test(path_approximate EXIT 1
                   ARGS --world Greedy --planner rrt --seed 7 --iterations 20 --quiet --path path.txt
                        --tree tree.graphml
                   OUTPUT "status: +APPROXIMATE_SOLUTION.*path: +path.txt \\([0-9]+ states, approximate\\)"
                   PATH path.txt GRAPHML tree.graphml)
ompl_dirt_cli_test(path_directory EXIT 2 ARGS --path no_such_dir/path.txt
                   ERROR "--path: directory 'no_such_dir' does not exist")
ompl_dirt_cli_test(tree_directory EXIT 2 ARGS --tree no_such_dir/tree.graphml
                   ERROR "--tree: directory 'no_such_dir' does not exist")
ompl_dirt_cli_test(outputs_same_file EXIT 2 ARGS --svg out.txt --path ./out.txt
                   ERROR "--path: '\\./out\\.txt' is also the file of --svg")

# --start, --goal with a heading, --vehicle and --trajectory: a pose goal, a vehicle file, the solution sampled in time.
ompl_dirt_cli_test(pose_goal_vehicle_trajectory EXIT 0
                   ARGS --world Greedy --seed 1 --iterations 20000 --quiet --start 0,0,0.5 --goal 20,20,1.5708
                        --goal-radius 1 --heading-tolerance 0.3 --vehicle ${PROJECT_SOURCE_DIR}/vehicles/paper.yaml
                        --trajectory out.yaml --period 0.5
                   OUTPUT "status: +EXACT_SOLUTION.*trajectory: +out.yaml \\([0-9]+ poses every 0.50 s\\)")
ompl_dirt_cli_test(depot_map EXIT 0
                   ARGS --world ${PROJECT_SOURCE_DIR}/maps/depot.yaml --unknown-free --start 2,2,0 --goal 25,9.5
                        --seed 1 --iterations 30000 --quiet
                   OUTPUT "world: +depot .*status: +EXACT_SOLUTION.*path check: +passed")
ompl_dirt_cli_test(vehicle_impossible EXIT 2
                   ARGS --vehicle ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/vehicles/negative_track.yaml --iterations 10
                   ERROR "--vehicle: .*negative_track.yaml: track_width: '-0.6' is not above 0")
ompl_dirt_cli_test(vehicle_missing EXIT 2 ARGS --vehicle no_such.yaml --iterations 10
                   ERROR "--vehicle: no_such.yaml: no such vehicle file")
ompl_dirt_cli_test(goal_four_numbers EXIT 2 ARGS --goal 1,2,3,4
                   ERROR "--goal: '1,2,3,4' is not X,Y or X,Y,THETA")
ompl_dirt_cli_test(start_in_box EXIT 2 ARGS --start 10,10,0 --iterations 10
                   ERROR "start pose collides with box 1")
ompl_dirt_cli_test(heading_tolerance_without_heading EXIT 2 ARGS --heading-tolerance 0.3 --iterations 10
                   ERROR "a goal heading tolerance needs a goal heading")
ompl_dirt_cli_test(period_without_trajectory EXIT 2 ARGS --period 0.5
                   ERROR "--period: without --trajectory there is nothing to sample")
ompl_dirt_cli_test(trajectory_extension EXIT 2 ARGS --trajectory out.txt
                   ERROR "--trajectory: 'out.txt' is neither .csv nor .yaml")

# --sampler: the catalog's names; only DIRT (maneuver sets) and RRT (directed sampler) use one.
ompl_dirt_cli_test(unknown_sampler EXIT 2 ARGS --sampler bogus
                   ERROR "--sampler: unknown sampler 'bogus' \\(expected one of: random, curated, fc-exploit")
ompl_dirt_cli_test(sampler_with_sst EXIT 2 ARGS --planner sst --sampler curated ERROR "sst samples plain controls")
ompl_dirt_cli_test(sampler_with_sst_ompl EXIT 2 ARGS --planner sst-ompl --sampler curated
                   ERROR "sst-ompl samples plain controls")
ompl_dirt_cli_test(learned_sampler_without_models EXIT 2 ARGS --sampler fc-all --models no_such_dir --iterations 10
                   ERROR "--models: no_such_dir/fc.model")
ompl_dirt_cli_test(rrt_with_learned_sampler EXIT 0 ARGS --planner rrt --sampler conv-exploit --seed 3 --iterations 2000
                   OUTPUT "planner: +RRT\n")
