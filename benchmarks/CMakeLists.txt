find_package(benchmark REQUIRED)

add_executable(ompl_dirt_microbenchmarks MicroBenchmarks.cpp)
target_link_libraries(ompl_dirt_microbenchmarks PRIVATE ompl_dirt benchmark::benchmark)
target_compile_options(ompl_dirt_microbenchmarks PRIVATE -Wall -Wextra)
