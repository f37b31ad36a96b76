find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: every tests/unit/*Test.cpp goes into one gtest binary.
file(GLOB unit_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*Test.cpp)
add_executable(ompl_dirt_unit_tests ${unit_test_sources})
target_link_libraries(ompl_dirt_unit_tests PRIVATE ompl_dirt PNG::PNG GTest::gtest GTest::gtest_main)
target_compile_definitions(ompl_dirt_unit_tests PRIVATE OMPL_DIRT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The library's private classes with tests of their own (DIRT's tree: planner/dirt/DirtTree.h).
target_include_directories(ompl_dirt_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(ompl_dirt_unit_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(ompl_dirt_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# ompl_dirt_benchmark's configuration files and command line, against the tool's own libraries.
if(TARGET ompl_dirt_benchmark_command_line)
    add_executable(ompl_dirt_benchmark_tool_tests benchmark/BenchmarkConfigTest.cpp benchmark/ExperimentPropertiesTest.cpp
                                                  benchmark/RunProgressTest.cpp)
    target_link_libraries(ompl_dirt_benchmark_tool_tests PRIVATE ompl_dirt_benchmark_command_line GTest::gtest
                                                                 GTest::gtest_main)
    target_compile_options(ompl_dirt_benchmark_tool_tests PRIVATE -Wall -Wextra)
    gtest_discover_tests(ompl_dirt_benchmark_tool_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS benchmark)
endif()

# Command-line tools, run as a user would; every tool's usage errors are tested by ompl_dirt_usage_test().
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/UsageErrorTest.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/ToolRunTest.cmake)
if(OMPL_DIRT_BUILD_DEMOS)
    include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CliTests.cmake OPTIONAL)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/BenchmarkTests.cmake OPTIONAL)
# Two processes with one seed plan and benchmark alike.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/DeterminismTests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/LongRunTests.cmake OPTIONAL)

# No include cycle between the library's folders.
include(${CMAKE_CURRENT_SOURCE_DIR}/layering/LayeringTests.cmake)
# README command 1 then command 2 in one build directory.
include(${CMAKE_CURRENT_SOURCE_DIR}/scripts/ScriptsTests.cmake)
# A private single-node Slurm cluster runs an array job and a job that depends on it.
include(${CMAKE_CURRENT_SOURCE_DIR}/slurm/SlurmTests.cmake)
# scripts/sweep.sh: sharded sweeps on Slurm and with GNU parallel equal the unsharded runs.
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep/SweepTests.cmake)
# package.xml carries the project's version.
include(${CMAKE_CURRENT_SOURCE_DIR}/packaging/PackagingTests.cmake)

# A downstream project built against the installed package.
include(${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CollectTests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/WorldsTests.cmake)

# DIRT as a drop-in on control problems written like OMPL's demos, and several planners in several threads.
if(TARGET ompl_dirt_ompl_style)
    add_executable(ompl_dirt_conformance_tests conformance/ConformanceTest.cpp conformance/ThreadSafetyTest.cpp)
    target_link_libraries(ompl_dirt_conformance_tests PRIVATE ompl_dirt_ompl_style GTest::gtest GTest::gtest_main)
    target_compile_options(ompl_dirt_conformance_tests PRIVATE -Wall -Wextra)
    gtest_discover_tests(ompl_dirt_conformance_tests TEST_FILTER "-ThreadSafety*:DirtThreads*" DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS conformance)
    gtest_discover_tests(ompl_dirt_conformance_tests TEST_FILTER "ThreadSafety*:DirtThreads*" TEST_PREFIX "threads."
                         DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)
endif()
