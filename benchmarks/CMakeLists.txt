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
                                   experiment/BenchmarkRunner.cpp experiment/BenchmarkSummary.cpp
                                   experiment/Interruption.cpp experiment/LongRun.cpp experiment/Machine.cpp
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

# The paper's table from the database ompl_benchmark_statistics makes (its plots: scripts/benchmark_frame.py --plots,
# matplotlib). Reading the database (by column name), the statistics and the tables are a library of their own that
# only the report links, so that the planning library does not depend on SQLite.
find_package(SQLite3 REQUIRED)
ompl_dirt_add_tool_library(ompl_dirt_report_lib
                           SOURCES report/BenchmarkDatabase.cpp report/MarkdownReport.cpp report/RunStatistics.cpp
                                   report/SqliteDatabase.cpp
                           LIBRARIES ompl_dirt_cli ompl_dirt PRIVATE_LIBRARIES ompl_dirt_benchmarking SQLite::SQLite3)
ompl_dirt_add_tool_library(ompl_dirt_report_command_line SOURCES ReportCommandLine.cpp LIBRARIES ompl_dirt_report_lib)
ompl_dirt_add_tool(ompl_dirt_report ompl_dirt_report.cpp LIBRARIES ompl_dirt_report_command_line INSTALL)

# DIRT as a drop-in against OMPL's RRT and KPIECE1 on the OMPL-style control problems.
if(TARGET ompl_dirt_ompl_style)
    ompl_dirt_add_tool_library(ompl_dirt_conformance_command_line SOURCES ConformanceCommandLine.cpp
                               LIBRARIES ompl_dirt_cli)
    ompl_dirt_add_tool(ompl_dirt_conformance ompl_dirt_conformance.cpp
                       LIBRARIES ompl_dirt_conformance_command_line ompl_dirt_ompl_style)
endif()
