# What the command-line tools in demos/, benchmarks/ and learning/ share: usage errors and the exit codes of
# main(), interruptions, flag values, the world and problem flags, --param planner parameters, one plan, the path file, the
# progress display, formatting. Tool
# code, so a static library that is neither part of the planning library nor installed.
add_library(ompl_dirt_cli STATIC CommandLineSupport.cpp ProblemArguments.cpp PlanOutputs.cpp
                             Progress.cpp Shard.cpp)
target_include_directories(ompl_dirt_cli PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(ompl_dirt_cli PUBLIC ompl_dirt Boost::program_options)
target_compile_options(ompl_dirt_cli PRIVATE -Wall -Wextra -Wpedantic)
