# scripts/sweep.sh: a 4-shard benchmark sweep and a 4-shard collection sweep (then training on the merged data),
# each against the same command unsharded (tests/sweep/SweepTest.sh), with GNU parallel and on a private
# single-node Slurm cluster (tests/slurm/private-slurm.sh; skipped, with a message saying why, where its daemons
# cannot start); and the runner's usage errors. Label sweep; the Slurm test also slurm. They use every core, so each
# runs alone.
find_program(OMPL_DIRT_BENCHMARK_STATISTICS ompl_benchmark_statistics HINTS /usr/bin
             DOC "OMPL's ompl_benchmark_statistics, which merges benchmark logs into a database")
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT (TARGET ompl_dirt_benchmark AND TARGET ompl_dirt_collect AND OMPL_DIRT_BENCHMARK_STATISTICS AND
        Python3_Interpreter_FOUND))
    message(STATUS "The sweep tests need the benchmark and the demos built, ompl_benchmark_statistics and Python 3: "
                   "not registered")
    return()
endif()

set(ompl_dirt_sweep_test ${CMAKE_CURRENT_LIST_DIR}/SweepTest.sh)
add_test(NAME sweep_parallel_benchmark_and_collect
         COMMAND bash ${ompl_dirt_sweep_test} parallel ${CMAKE_CURRENT_BINARY_DIR}/sweep_parallel ${PROJECT_BINARY_DIR}
                 ${Python3_EXECUTABLE})
add_test(NAME slurm_sweep_benchmark_and_collect
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../slurm/run-with-private-slurm.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep_cluster
                 bash ${ompl_dirt_sweep_test} slurm ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm ${PROJECT_BINARY_DIR}
                 ${Python3_EXECUTABLE})
set_tests_properties(sweep_parallel_benchmark_and_collect PROPERTIES LABELS sweep TIMEOUT 300 RUN_SERIAL TRUE)
set_tests_properties(slurm_sweep_benchmark_and_collect PROPERTIES
                     LABELS "sweep;slurm" TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

add_test(NAME sweep_shard_resume
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/ShardResumeTest.sh ${CMAKE_CURRENT_BINARY_DIR}/sweep_shard_resume
                 $<TARGET_FILE:ompl_dirt_benchmark> ${PROJECT_SOURCE_DIR}/tests/cli/KillWhen.sh ${Python3_EXECUTABLE})
set_tests_properties(sweep_shard_resume PROPERTIES LABELS sweep TIMEOUT 60)

add_test(NAME sweep_usage_errors
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/SweepUsageTest.sh ${CMAKE_CURRENT_BINARY_DIR}/sweep_usage
                 ${PROJECT_BINARY_DIR})
set_tests_properties(sweep_usage_errors PROPERTIES LABELS sweep TIMEOUT 60)

# The sweep's throughput benchmark (benchmarks/sweep_throughput.sh) in its --quick size: it runs to its table.
add_test(NAME sweep_throughput_quick
         COMMAND bash ${PROJECT_SOURCE_DIR}/benchmarks/sweep_throughput.sh --quick --bin ${PROJECT_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_throughput)
set_tests_properties(sweep_throughput_quick PROPERTIES LABELS "sweep;benchmark" TIMEOUT 120 RUN_SERIAL TRUE
                     PASS_REGULAR_EXPRESSION "merge of 1000 runs in [0-9]+ shard logs: ompl_benchmark_statistics")
