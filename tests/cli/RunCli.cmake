# Runs ompl_dirt_plan once, as a user would, and checks what it did. Called by the tests in CliTests.cmake:
#   cmake -DTOOL=<exe> -DWORK_DIR=<dir> -DEXPECT_EXIT=<code> [-DARGS=a|b|c] [-DEXPECT_ERROR=<regex>]
#         [-DEXPECT_OUTPUT=<regex>] [-DEXPECT_SVG=<file name>]
#         [-DEXPECT_PATH=<file name>] [-DEXPECT_GRAPHML=<file name> [-DPYTHON3=<exe>]]
#         [-DEXPECT_REPRODUCIBLE=ON] -P RunCli.cmake
# EXPECT_PATH: a --path table (docs/outputs.md): a '# ' header naming the columns, then at least two rows (start
# and one more state) of that many numbers, the start row's controls and duration 0. EXPECT_GRAPHML: a --tree
# file, a GraphML document with nodes; with PYTHON3 also parsed by xml.etree, which must find as many nodes as
# the report's "tree size: N vertices", each with "coords" of the same length.
# ARGS separates the tool's arguments with '|' (a ';' would not survive add_test). The tool runs in WORK_DIR,
# emptied first, so relative paths in ARGS refer to it. Usage errors (exit code 2) are UsageErrorTest.cmake's.
foreach(required TOOL WORK_DIR EXPECT_EXIT)
    if(NOT DEFINED ${required})
        message(FATAL_ERROR "RunCli.cmake: ${required} is not set")
    endif()
endforeach()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

string(REPLACE "|" ";" arguments "${ARGS}")
execute_process(COMMAND "${TOOL}" ${arguments}
                WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE error)
set(report "command: ${TOOL} ${arguments}\nexit code: ${exit_code}\n--- stdout\n${output}--- stderr\n${error}---")

if(NOT exit_code STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}\n${report}")
endif()
if(DEFINED EXPECT_ERROR AND NOT error MATCHES "${EXPECT_ERROR}")
    message(FATAL_ERROR "stderr does not match '${EXPECT_ERROR}'\n${report}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT output MATCHES "${EXPECT_OUTPUT}")
    message(FATAL_ERROR "stdout does not match '${EXPECT_OUTPUT}'\n${report}")
endif()
# written_file(<variable> <file name> <what>): the file the run must have written into WORK_DIR; sets <variable>
# to its path and reads it into <variable>_text.
function(written_file variable name what)
    set(file "${WORK_DIR}/${name}")
    if(NOT EXISTS "${file}")
        message(FATAL_ERROR "no ${what} ${file}\n${report}")
    endif()
    file(READ "${file}" text)
    set(${variable} "${file}" PARENT_SCOPE)
    set(${variable}_text "${text}" PARENT_SCOPE)
endfunction()

if(DEFINED EXPECT_SVG)
    written_file(svg "${EXPECT_SVG}" picture)
    set(picture "${svg_text}")
    string(FIND "${picture}" "<svg" svg_open)
    string(FIND "${picture}" "</svg>" svg_close)
    if(svg_open EQUAL -1 OR svg_close EQUAL -1 OR svg_close LESS svg_open)
        message(FATAL_ERROR "${svg} is not an SVG document (no '<svg' ... '</svg>')\n${report}")
    endif()
endif()
if(DEFINED EXPECT_PATH)
    written_file(table "${EXPECT_PATH}" "path file")
    file(STRINGS "${table}" rows)
    list(POP_FRONT rows header)
    if(NOT header MATCHES "^# [a-z_0-9]+( [a-z_0-9]+)* duration$")
        message(FATAL_ERROR "${table}: the first line '${header}' is not '# <column> ... duration'\n${report}")
    endif()
    string(REGEX MATCHALL "[^ ]+" columns "${header}")
    list(LENGTH columns columns)
    math(EXPR columns "${columns} - 1")  # the '#'
    list(LENGTH rows row_count)
    if(row_count LESS 2)
        message(FATAL_ERROR "${table}: ${row_count} rows, expected the start and at least one more state\n${report}")
    endif()
    set(number "-?[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?")
    foreach(row IN LISTS rows)
        string(REGEX MATCHALL "[^ ]+" fields "${row}")
        list(LENGTH fields field_count)
        string(REGEX REPLACE "${number}" "" rest "${row}")
        if(NOT field_count EQUAL columns OR NOT rest MATCHES "^ *$")
            message(FATAL_ERROR "${table}: the row '${row}' is not ${columns} numbers as the header names\n${report}")
        endif()
    endforeach()
    list(GET rows 0 start)
    if(NOT start MATCHES " 0 0$")
        message(FATAL_ERROR "${table}: the start row '${start}' does not end in zero controls and duration\n${report}")
    endif()
endif()
if(DEFINED EXPECT_GRAPHML)
    written_file(graphml "${EXPECT_GRAPHML}" "tree file")
    if(NOT graphml_text MATCHES "<graphml [^>]*>.*<node id=\"n0\">.*</graphml>")
        message(FATAL_ERROR "${graphml} is not a GraphML document with nodes\n${report}")
    endif()
    if(PYTHON3)
        if(NOT output MATCHES "tree size: +([0-9]+) vertices")
            message(FATAL_ERROR "no tree size in the report\n${report}")
        endif()
        set(vertices ${CMAKE_MATCH_1})
        string(CONCAT parse
               "import sys, xml.etree.ElementTree as ET\n"
               "ns = {'g': 'http://graphml.graphdrawing.org/xmlns'}\n"
               "root = ET.parse(sys.argv[1]).getroot()\n"
               "key = [k.get('id') for k in root.findall('g:key', ns) if k.get('attr.name') == 'coords'][0]\n"
               "nodes = root.findall('g:graph/g:node', ns)\n"
               "coords = [[float(v) for v in n.find('g:data', ns).text.split(',')] for n in nodes]\n"
               "assert all(n.find('g:data', ns).get('key') == key for n in nodes)\n"
               "print(len(nodes), len(root.findall('g:graph/g:edge', ns)), sorted({len(c) for c in coords}))\n")
        execute_process(COMMAND "${PYTHON3}" -c "${parse}" "${graphml}"
                        RESULT_VARIABLE parse_code OUTPUT_VARIABLE parsed ERROR_VARIABLE parse_error)
        if(NOT parse_code EQUAL 0 OR NOT parsed MATCHES "^${vertices} [0-9]+ \\[[0-9]+\\]\n$")
            message(FATAL_ERROR "xml.etree on ${graphml}: '${parsed}' (expected ${vertices} nodes, one coords length)"
                                "\n${parse_error}\n${report}")
        endif()
    endif()
endif()
if(EXPECT_REPRODUCIBLE)
    # A second run must print the same report; only the measured planning time may differ.
    execute_process(COMMAND "${TOOL}" ${arguments}
                    WORKING_DIRECTORY "${WORK_DIR}"
                    RESULT_VARIABLE second_exit_code OUTPUT_VARIABLE second_output ERROR_VARIABLE second_error)
    # Wall times and the process's memory are the only parts allowed to differ: "planning time: 0.14 s",
    # "first solution time: 0.05", "peak resident memory: 31.2".
    set(first "${output}")
    set(second "${second_output}")
    foreach(text first second)
        string(REGEX REPLACE "(planning time|solution time|peak resident memory):? [^\n]*" "" ${text} "${${text}}")
    endforeach()
    if(NOT second_exit_code STREQUAL exit_code OR NOT first STREQUAL second)
        message(FATAL_ERROR "a second run differs\n${report}\n--- second stdout\n${second_output}---")
    endif()
endif()
message(STATUS "${report}")
