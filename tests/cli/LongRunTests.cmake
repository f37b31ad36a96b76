# Tests of ompl_dirt_longrun (label: benchmark). This file has two roles:
# - included by tests/CMakeLists.txt, it declares the tests;
# - run as `cmake -DLONGRUN=<tool> -DWORK_DIR=<dir> -P LongRunTests.cmake`, it is the smoke test: --quick on both
#   embedded worlds with the default samplers (the catalog's but the collision-screened ones), expecting a table row per run with a peak resident memory, the
#   node counts, a best cost and a rate at each of its three checkpoints (500, 2000 and 10000 iterations), the line
#   saying what the peaks are (each run's own, the runs sharing one process), and the machine and load lines.
# Its usage errors are ompl_dirt_usage_test()s (UsageErrorTest.cmake).

if(CMAKE_SCRIPT_MODE_FILE)
    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")
    execute_process(COMMAND "${LONGRUN}" --quick WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    set(report "command: ${LONGRUN} --quick\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
    if(NOT code STREQUAL "0")
        message(FATAL_ERROR "ompl_dirt_longrun --quick failed\n${report}")
    endif()
    set(header "| world | sampler | iterations | peak RSS (MiB) | active | inactive | freed | best cost (s) |"
               " it/s at 500 | it/s at 2000 | it/s at 10000 | last / first | CPU (s) | wall (s) |")
    string(CONCAT header ${header})
    string(FIND "${out}" "\n${header}\n|---|---|---:|" at)
    if(at LESS 0)
        message(FATAL_ERROR "no table header\n${report}")
    endif()
    # A peak of a few MiB at least (the process's libraries alone are more), a positive count of active nodes, a
    # solution on these worlds and three positive rates.
    set(number "[0-9]+")
    set(row "[1-9][0-9]*\\.[0-9] \\| [1-9][0-9]* \\| ${number} \\| ${number} \\| [0-9]+\\.[0-9][0-9] \\|"
            " [1-9][0-9]* \\| [1-9][0-9]* \\| [1-9][0-9]* \\| [0-9]+\\.[0-9][0-9] \\| [0-9.]+ \\| [0-9.]+ \\|\n")
    string(CONCAT row ${row})
    foreach(world Greedy Explore)
        foreach(sampler random curated fc-exploit fc-all conv-exploit conv-all)
            if(NOT out MATCHES "\n\\| ${world} \\| ${sampler} \\| 10000 \\| ${row}")
                message(FATAL_ERROR "no complete row for ${world}, ${sampler}\n${report}")
            endif()
        endforeach()
    endforeach()
    if(out MATCHES "-screened \\|")
        message(FATAL_ERROR "a collision-screened sampler among the default ones\n${report}")
    endif()
    if(NOT out MATCHES "\npeak RSS: (each run's own|the process's peak \\(VmHWM\\) since it started)")
        message(FATAL_ERROR "no line on what the peaks are\n${report}")
    endif()
    if(NOT out MATCHES "\nmachine: [^\n]*OMPL 1\\.5\\.2[^\n]*\nbefore the runs: load average: [0-9.]+ [0-9.]+ [0-9.]+ ")
        message(FATAL_ERROR "no machine and load lines\n${report}")
    endif()
    return()
endif()

# ---- Declaring the tests ---------------------------------------------------------------------------------------

if(NOT TARGET ompl_dirt_longrun)
    return()
endif()

add_test(NAME longrun_quick
         COMMAND ${CMAKE_COMMAND} -DLONGRUN=$<TARGET_FILE:ompl_dirt_longrun>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/longrun/quick -P ${CMAKE_CURRENT_LIST_FILE})
set_tests_properties(longrun_quick PROPERTIES LABELS benchmark TIMEOUT 300)

ompl_dirt_usage_test(longrun_too_few_iterations ompl_dirt_longrun "--iterations: '99' is not an integer from 100"
                     LABEL benchmark ARGS --iterations 99)
ompl_dirt_usage_test(longrun_unknown_sampler ompl_dirt_longrun "--sampler: unknown sampler 'foo'" LABEL benchmark
                     ARGS --sampler random,foo)
ompl_dirt_usage_test(longrun_unknown_world ompl_dirt_longrun "no_such\\.world" LABEL benchmark
                     ARGS --world no_such.world)
ompl_dirt_usage_test(longrun_missing_models ompl_dirt_longrun "--models: .*no_such_dir" LABEL benchmark
                     ARGS --sampler conv-all --models no_such_dir)
ompl_dirt_usage_test(longrun_zero_seed ompl_dirt_longrun "--seed: '0'" LABEL benchmark ARGS --seed 0)
ompl_dirt_usage_test(longrun_positional ompl_dirt_longrun "see --help" LABEL benchmark ARGS extra)
# --vehicle as in ompl_dirt_plan: a vehicle file is read before the first run; one that does not load is a usage error.
ompl_dirt_usage_test(longrun_vehicle_impossible ompl_dirt_longrun
                     "--vehicle: .*negative_track.yaml: track_width: '-0.6' is not above 0" LABEL benchmark
                     ARGS --vehicle ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/vehicles/negative_track.yaml)
ompl_dirt_usage_test(longrun_vehicle_missing ompl_dirt_longrun "--vehicle: no_such.yaml: no such vehicle file"
                     LABEL benchmark ARGS --vehicle no_such.yaml)
ompl_dirt_usage_test(longrun_steps_reversed ompl_dirt_longrun "--min-steps \\(30\\) exceeds --max-steps \\(20\\)"
                     LABEL benchmark ARGS --min-steps 30 --max-steps 20)
ompl_dirt_tool_run_test(longrun_vehicle ompl_dirt_longrun LABEL benchmark
                        OUTPUT "\\| Greedy \\| random \\| 1000 \\| [0-9.]+ \\|"
                        ARGS --world Greedy --sampler random --iterations 1000
                             --vehicle ${PROJECT_SOURCE_DIR}/vehicles/paper.yaml)
ompl_dirt_usage_test(longrun_unknown_param ompl_dirt_longrun "--param: unknown parameter 'nope' for DIRT"
                     LABEL benchmark ARGS --param nope=1)
ompl_dirt_usage_test(longrun_reserved_param ompl_dirt_longrun "--param: .*maneuver_sampler" LABEL benchmark
                     ARGS --param dirt.maneuver_sampler=curated)
ompl_dirt_tool_run_test(longrun_param ompl_dirt_longrun LABEL benchmark
                        OUTPUT "\\| Greedy \\| random \\| 1000 \\| [0-9.]+ \\|.*DIRT parameters: region_index=0"
                        ARGS --world Greedy --sampler random --iterations 1000 --param region_index=0)
