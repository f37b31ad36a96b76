# Command-line tools. Each one's command line (flags and their parsing) is a library of its own, which the tool and
# its fuzz target (tests/fuzz/) link.
ompl_dirt_add_tool_library(ompl_dirt_plan_command_line SOURCES PlanCommandLine.cpp LIBRARIES ompl_dirt_cli)
ompl_dirt_add_tool(ompl_dirt_plan ompl_dirt_plan.cpp LIBRARIES ompl_dirt_plan_command_line ompl_dirt INSTALL)
ompl_dirt_add_tool_library(ompl_dirt_collect_command_line SOURCES CollectCommandLine.cpp LIBRARIES ompl_dirt_cli)
ompl_dirt_add_tool(ompl_dirt_collect ompl_dirt_collect.cpp LIBRARIES ompl_dirt_collect_command_line ompl_dirt INSTALL)
ompl_dirt_add_tool_library(ompl_dirt_worlds_command_line SOURCES WorldsCommandLine.cpp LIBRARIES ompl_dirt_cli)
ompl_dirt_add_tool(ompl_dirt_worlds ompl_dirt_worlds.cpp LIBRARIES ompl_dirt_worlds_command_line ompl_dirt INSTALL)

# Control problems written like OMPL's demos (no treaded vehicle), for the conformance tests and benchmark.
add_library(ompl_dirt_ompl_style STATIC ompl_style/OmplStyleProblems.cpp ompl_style/PlanarProblems.cpp)
target_include_directories(ompl_dirt_ompl_style PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ompl_style)
target_link_libraries(ompl_dirt_ompl_style PUBLIC ompl_dirt)
target_compile_options(ompl_dirt_ompl_style PRIVATE -Wall -Wextra)
