# The one usage-error test of every command-line tool. This file has two roles:
# - included by tests/CMakeLists.txt, it defines
#     ompl_dirt_usage_test(<test name> <tool target> <stderr regex> [LABEL <label>] [SETUP <input kind>]
#                          [DEFINE <variable>=<value>...] ARGS <arg>...)
#   a test that runs the tool with ARGS in its own directory under the build tree, emptied first and, with SETUP,
#   given an input file there (see below), and expects exit code 2, nothing on stdout and exactly one stderr line
#   "<tool>: error: <problem>" matching the regex. DEFINE passes variables to SETUP.
# - run as `cmake -DTOOL=... -DARGS=a|b -DEXPECT_ERROR=... -DWORK_DIR=... [-DSETUP=...] -P UsageErrorTest.cmake`, it
#   is the test itself.
# SETUP kinds:
#   malformed_world   FILE: a world file whose 'bounds' line has three values instead of four;
#   text_file         FILE: a text file that is neither a database nor a data file.

if(CMAKE_SCRIPT_MODE_FILE)
    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")
    if(SETUP STREQUAL "malformed_world")
        file(WRITE "${WORK_DIR}/${FILE}" "format ompl_dirt_world 1\nname Broken\nbounds -10 -10 30\n"
                                       "start 0 0 0\ngoal 20 20 0.5\n")
    elseif(SETUP STREQUAL "text_file")
        file(WRITE "${WORK_DIR}/${FILE}" "Experiment Greedy\nnot a database, not a data file\n")
    elseif(DEFINED SETUP AND NOT SETUP STREQUAL "")
        message(FATAL_ERROR "UsageErrorTest.cmake: unknown SETUP '${SETUP}'")
    endif()

    string(REPLACE "|" ";" arguments "${ARGS}")
    execute_process(COMMAND "${TOOL}" ${arguments} WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    get_filename_component(tool_name "${TOOL}" NAME_WE)
    set(report "command: ${TOOL} ${arguments}\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
    if(NOT code STREQUAL "2")
        message(FATAL_ERROR "expected exit code 2\n${report}")
    endif()
    if(NOT err MATCHES "^${tool_name}: error: [^\n]+\n$")
        message(FATAL_ERROR "expected one stderr line '${tool_name}: error: <problem>'\n${report}")
    endif()
    if(NOT err MATCHES "${EXPECT_ERROR}")
        message(FATAL_ERROR "stderr does not match '${EXPECT_ERROR}'\n${report}")
    endif()
    if(NOT out STREQUAL "")
        message(FATAL_ERROR "expected nothing on stdout\n${report}")
    endif()
    return()
endif()

set(ompl_dirt_usage_error_script ${CMAKE_CURRENT_LIST_FILE} CACHE INTERNAL "")

function(ompl_dirt_usage_test name target error)
    cmake_parse_arguments(PARSE_ARGV 3 test "" "LABEL;SETUP" "DEFINE;ARGS")
    if(NOT test_LABEL)
        set(test_LABEL cli)
    endif()
    string(REPLACE ";" "|" joined_args "${test_ARGS}")
    set(definitions "")
    foreach(definition ${test_DEFINE})
        list(APPEND definitions "-D${definition}")
    endforeach()
    add_test(NAME ${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${target}> "-DARGS=${joined_args}"
                     "-DEXPECT_ERROR=${error}" "-DSETUP=${test_SETUP}" ${definitions}
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/usage_errors/${name} -P ${ompl_dirt_usage_error_script})
    set_tests_properties(${name} PROPERTIES LABELS ${test_LABEL} TIMEOUT 60)
endfunction()
