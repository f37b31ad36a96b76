# Runs ompl_dirt_plan once, as a user would, and checks what it did. Called by the tests in CliTests.cmake:
#   cmake -DTOOL=<exe> -DWORK_DIR=<dir> -DEXPECT_EXIT=<code> [-DARGS=a|b|c] [-DEXPECT_ERROR=<regex>]
#         [-DEXPECT_OUTPUT=<regex>] [-DMALFORMED_WORLD=<file name>] [-DEXPECT_SVG=<file name>]
#         [-DEXPECT_REPRODUCIBLE=ON] -P RunCli.cmake
# ARGS separates the tool's arguments with '|' (a ';' would not survive add_test). The tool runs in WORK_DIR,
# emptied first, so relative paths in ARGS refer to it. Exit code 2 must come with exactly one stderr line
# "ompl_dirt_plan: error: <problem>".
foreach(required TOOL WORK_DIR EXPECT_EXIT)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "RunCli.cmake: ${required} is not set")
    endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
if(DEFINED MALFORMED_WORLD)
    # A 'bounds' line with three values instead of four.
    file(WRITE "${WORK_DIR}/${MALFORMED_WORLD}" "format ompl_dirt_world 1\nname Broken\nbounds -10 -10 30\n"
                                              "start 0 0 0\ngoal 20 20 0.5\n")
endif()

string(REPLACE "|" ";" arguments "${ARGS}")
execute_process(COMMAND "${TOOL}" ${arguments}
                WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE error)
set(report "command: ${TOOL} ${arguments}\nexit code: ${exit_code}\n--- stdout\n${output}--- stderr\n${error}---")

if(NOT exit_code STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}\n${report}")
endif()
if(EXPECT_EXIT EQUAL 2)
    if(NOT error MATCHES "^ompl_dirt_plan: error: [^\n]+\n$")
        message(FATAL_ERROR "expected one stderr line 'ompl_dirt_plan: error: <problem>'\n${report}")
    endif()
    if(NOT output STREQUAL "")
        message(FATAL_ERROR "expected nothing on stdout for a usage error\n${report}")
    endif()
endif()
if(DEFINED EXPECT_ERROR AND NOT error MATCHES "${EXPECT_ERROR}")
    message(FATAL_ERROR "stderr does not match '${EXPECT_ERROR}'\n${report}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT output MATCHES "${EXPECT_OUTPUT}")
    message(FATAL_ERROR "stdout does not match '${EXPECT_OUTPUT}'\n${report}")
endif()
if(DEFINED EXPECT_SVG)
    set(svg "${WORK_DIR}/${EXPECT_SVG}")
    if(NOT EXISTS "${svg}")
        message(FATAL_ERROR "no picture ${svg}\n${report}")
    endif()
    file(READ "${svg}" picture)
    string(FIND "${picture}" "<svg" svg_open)
    string(FIND "${picture}" "</svg>" svg_close)
    if(svg_open EQUAL -1 OR svg_close EQUAL -1 OR svg_close LESS svg_open)
        message(FATAL_ERROR "${svg} is not an SVG document (no '<svg' ... '</svg>')\n${report}")
    endif()
endif()
if(EXPECT_REPRODUCIBLE)
    # A second run must print the same report; only the measured planning time may differ.
    execute_process(COMMAND "${TOOL}" ${arguments}
                    WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE second_exit_code OUTPUT_VARIABLE second_output ERROR_VARIABLE second_error)
    # Wall times are the only part allowed to differ: "planning time: 0.14 s", "iteration 6955, 0.05 s".
    set(first "${output}")
    set(second "${second_output}")
    foreach(text first second)
        string(REGEX REPLACE "planning time:? [^\n]*" "" ${text} "${${text}}")
        string(REGEX REPLACE "(iteration [0-9]+), [0-9.e+-]+ s" "\\1" ${text} "${${text}}")
    endforeach()
    if(NOT second_exit_code STREQUAL exit_code OR NOT first STREQUAL second)
        message(FATAL_ERROR "a second run differs\n${report}\n--- second stdout\n${second_output}---")
    endif()
endif()
message(STATUS "${report}")
