find_package(benchmark REQUIRED)

add_executable(ompl_dirt_microbenchmarks MicroBenchmarks.cpp)
target_link_libraries(ompl_dirt_microbenchmarks PRIVATE ompl_dirt benchmark::benchmark)
target_compile_options(ompl_dirt_microbenchmarks PRIVATE -Wall -Wextra)

# DIRT against OMPL's SST and RRT with ompl::tools::Benchmark; its logs load into ompl_benchmark_statistics. The
# experiments are the library ompl_dirt_benchmarking (experiment/); the tool is its command line.
add_library(ompl_dirt_benchmarking STATIC experiment/BenchmarkPlanners.cpp experiment/BenchmarkRunner.cpp
                                          experiment/BenchmarkSummary.cpp experiment/Machine.cpp
                                          experiment/RunRecorder.cpp)
target_include_directories(ompl_dirt_benchmarking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ompl_dirt_benchmarking PUBLIC ompl_dirt_cli ompl_dirt)
target_compile_definitions(ompl_dirt_benchmarking PRIVATE OMPL_DIRT_BUILD_TYPE="$<CONFIG>")
target_compile_options(ompl_dirt_benchmarking PRIVATE -Wall -Wextra -Wpedantic)
add_executable(ompl_dirt_benchmark ompl_dirt_benchmark.cpp)
target_link_libraries(ompl_dirt_benchmark PRIVATE ompl_dirt_benchmarking Boost::program_options)
target_compile_options(ompl_dirt_benchmark PRIVATE -Wall -Wextra -Wpedantic)

# The paper's table and SVG plots from the database ompl_benchmark_statistics makes. Reading the database (by column
# name), the statistics, the tables and the plots are a library of their own that only the report links, so that the
# planning library does not depend on SQLite.
find_package(SQLite3 REQUIRED)
add_library(ompl_dirt_report_lib STATIC report/BenchmarkDatabase.cpp report/MarkdownReport.cpp report/Report.cpp
                                        report/ReportPlots.cpp report/RunStatistics.cpp report/SqliteDatabase.cpp)
target_link_libraries(ompl_dirt_report_lib PUBLIC ompl_dirt_cli ompl_dirt PRIVATE SQLite::SQLite3)
target_compile_options(ompl_dirt_report_lib PRIVATE -Wall -Wextra -Wpedantic)
add_executable(ompl_dirt_report ompl_dirt_report.cpp)
target_link_libraries(ompl_dirt_report PRIVATE ompl_dirt_report_lib ompl_dirt_cli Boost::program_options)
target_compile_options(ompl_dirt_report PRIVATE -Wall -Wextra -Wpedantic)

install(TARGETS ompl_dirt_benchmark ompl_dirt_report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# DIRT as a drop-in against OMPL's RRT and KPIECE1 on the OMPL-style control problems.
if(TARGET ompl_dirt_ompl_style)
    add_executable(ompl_dirt_conformance ompl_dirt_conformance.cpp)
    target_link_libraries(ompl_dirt_conformance PRIVATE ompl_dirt_cli ompl_dirt_ompl_style Boost::program_options)
    target_compile_options(ompl_dirt_conformance PRIVATE -Wall -Wextra -Wpedantic)
endif()
