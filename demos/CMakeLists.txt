# Command-line tools.
add_executable(ompl_dirt_plan ompl_dirt_plan.cpp)
target_link_libraries(ompl_dirt_plan PRIVATE ompl_dirt_cli ompl_dirt Boost::program_options)
target_compile_options(ompl_dirt_plan PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS ompl_dirt_plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(ompl_dirt_collect ompl_dirt_collect.cpp)
target_link_libraries(ompl_dirt_collect PRIVATE ompl_dirt_cli ompl_dirt Boost::program_options)
target_compile_options(ompl_dirt_collect PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS ompl_dirt_collect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Control problems written like OMPL's demos (no treaded vehicle), for the conformance tests and benchmark.
add_library(ompl_dirt_ompl_style STATIC ompl_style/OmplStyleProblems.cpp ompl_style/PlanarProblems.cpp)
target_include_directories(ompl_dirt_ompl_style PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ompl_style)
target_link_libraries(ompl_dirt_ompl_style PUBLIC ompl_dirt)
target_compile_options(ompl_dirt_ompl_style PRIVATE -Wall -Wextra)
