find_package(benchmark REQUIRED)

add_executable(ompl_dirt_microbenchmarks MicroBenchmarks.cpp)
target_link_libraries(ompl_dirt_microbenchmarks PRIVATE ompl_dirt benchmark::benchmark)
target_compile_options(ompl_dirt_microbenchmarks PRIVATE -Wall -Wextra)
# The validity-check kernels also run on the shipped depot map.
target_compile_definitions(ompl_dirt_microbenchmarks PRIVATE OMPL_DIRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# DIRT against OMPL's SST and RRT with ompl::tools::Benchmark; its logs load into ompl_benchmark_statistics. The
# experiments are the library ompl_dirt_benchmarking (experiment/); the tool is its command line.
ompl_dirt_add_tool_library(ompl_dirt_benchmarking
                           SOURCES experiment/BenchmarkLog.cpp experiment/BenchmarkPlanners.cpp
                                   experiment/BenchmarkRunner.cpp experiment/LongRun.cpp experiment/Machine.cpp
                                   experiment/ResumableExperiment.cpp experiment/RunProgress.cpp
                                   experiment/RunRecorder.cpp
                           LIBRARIES ompl_dirt_cli ompl_dirt)
target_compile_definitions(ompl_dirt_benchmarking PRIVATE OMPL_DIRT_BUILD_TYPE="$<CONFIG>"
                                                          OMPL_DIRT_VERSION="${PROJECT_VERSION}")
# Each tool's command line (flags and their parsing) is a library of its own, which the tool and its fuzz target
# (tests/fuzz/) link.
ompl_dirt_add_tool_library(ompl_dirt_benchmark_command_line
                           SOURCES BenchmarkCommandLine.cpp configuration/BenchmarkConfig.cpp configuration/IniFile.cpp
                           LIBRARIES ompl_dirt_benchmarking)
ompl_dirt_add_tool(ompl_dirt_benchmark ompl_dirt_benchmark.cpp LIBRARIES ompl_dirt_benchmark_command_line INSTALL)

# Long DIRT runs (a million iterations per sampler and world), one after another: each run's peak memory, node counts
# and the iteration rate as the tree grows.
ompl_dirt_add_tool_library(ompl_dirt_longrun_command_line SOURCES LongRunCommandLine.cpp LIBRARIES ompl_dirt_cli ompl_dirt)
ompl_dirt_add_tool(ompl_dirt_longrun ompl_dirt_longrun.cpp LIBRARIES ompl_dirt_longrun_command_line ompl_dirt_benchmarking
                   INSTALL)

# The paper's table from the database ompl_benchmark_statistics makes: scripts/benchmark_report.py, in Python on the
# run statistics of scripts/benchmark_frame.py (whose --plots draws the plots with matplotlib). The command
# ompl_dirt_report runs it, here (benchmarks/ompl_dirt_report of the build tree) and installed (the scripts in
# share/ompl_dirt/scripts).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(report_script ${PROJECT_SOURCE_DIR}/scripts/benchmark_report.py)
configure_file(ompl_dirt_report.in ompl_dirt_report @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
               GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(OMPL_DIRT_REPORT ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirt_report CACHE INTERNAL "the ompl_dirt_report command")
set(installed_scripts ${CMAKE_INSTALL_DATADIR}/ompl_dirt/scripts)
file(RELATIVE_PATH bin_to_scripts ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${installed_scripts})
set(report_script "$(dirname \"$0\")/${bin_to_scripts}/benchmark_report.py")
configure_file(ompl_dirt_report.in installed/ompl_dirt_report @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/installed/ompl_dirt_report DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/benchmark_frame.py ${PROJECT_SOURCE_DIR}/scripts/benchmark_report.py
        DESTINATION ${installed_scripts})

# DIRT as a drop-in against OMPL's RRT and KPIECE1 on the OMPL-style control problems.
if(TARGET ompl_dirt_ompl_style)
    ompl_dirt_add_tool_library(ompl_dirt_conformance_command_line SOURCES ConformanceCommandLine.cpp
                               LIBRARIES ompl_dirt_cli)
    ompl_dirt_add_tool(ompl_dirt_conformance ompl_dirt_conformance.cpp
                       LIBRARIES ompl_dirt_conformance_command_line ompl_dirt_ompl_style)
endif()
