# The command-line tools and the libraries behind them (demos/, benchmarks/, learning/) are declared alike:
#
#   ompl_dirt_add_tool(<name> <main source> [LIBRARIES <target>...] [INSTALL] [NOT_PEDANTIC])
#     an executable on the shared command-line layer (tools/common, ompl_dirt_cli), linked to LIBRARIES, built with
#     the project's warnings (-Wpedantic left out with NOT_PEDANTIC, for headers such as libtorch's), installed into
#     bin/ with INSTALL;
#   ompl_dirt_add_tool_library(<name> SOURCES <source>... [LIBRARIES <target>...] [PRIVATE_LIBRARIES <target>...]
#                              [INCLUDE_DIRECTORY <dir>] [NOT_PEDANTIC])
#     the static library a tool's logic lives in; INCLUDE_DIRECTORY (default: the current source directory) is on
#     the include path of whatever links it.

function(ompl_dirt_tool_warnings target not_pedantic)
    if(not_pedantic)
        target_compile_options(${target} PRIVATE -Wall -Wextra)
    else()
        target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    endif()
endfunction()

function(ompl_dirt_add_tool name source)
    cmake_parse_arguments(PARSE_ARGV 2 tool "INSTALL;NOT_PEDANTIC" "" "LIBRARIES")
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${tool_LIBRARIES} ompl_dirt_cli Boost::program_options)
    ompl_dirt_tool_warnings(${name} "${tool_NOT_PEDANTIC}")
    if(tool_INSTALL)
        install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    endif()
endfunction()

function(ompl_dirt_add_tool_library name)
    cmake_parse_arguments(PARSE_ARGV 1 library "NOT_PEDANTIC" "INCLUDE_DIRECTORY" "SOURCES;LIBRARIES;PRIVATE_LIBRARIES")
    if(NOT library_INCLUDE_DIRECTORY)
        set(library_INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    add_library(${name} STATIC ${library_SOURCES})
    target_include_directories(${name} PUBLIC ${library_INCLUDE_DIRECTORY})
    target_link_libraries(${name} PUBLIC ${library_LIBRARIES} PRIVATE ${library_PRIVATE_LIBRARIES})
    ompl_dirt_tool_warnings(${name} "${library_NOT_PEDANTIC}")
endfunction()
