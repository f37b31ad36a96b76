# Determinism across processes (label: determinism). This file has two roles:
# - included by tests/CMakeLists.txt, it declares the tests;
# - run as `cmake -DMODE=... -P DeterminismTests.cmake`, it is the test itself:
#     MODE=plan: two ompl_dirt_plan processes with the same seed and iteration budget write byte-identical
#       planner data (--tree GraphML) and solution paths (--path), for the random, curated and a learned sampler;
#       a third process with another seed writes another tree, so the comparison can fail;
#     MODE=benchmark: two ompl_dirt_benchmark processes with the same seed write DIRT logs whose run rows are
#       identical in every property but the wall-clock ones (names with "time", and "memory"); progress
#       properties are sampled on the wall clock and left out.
# Each test works in its own directory under the build tree, emptied first.

if(CMAKE_SCRIPT_MODE_FILE)
    cmake_minimum_required(VERSION 3.16)
    function(run_tool name)
        execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                        ERROR_VARIABLE err)
        # ompl_dirt_plan exits 1 without an exact solution, which a short budget may leave; anything else fails.
        if(NOT code MATCHES "^[01]$")
            message(FATAL_ERROR "${name}: ${ARGN}\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
        endif()
    endfunction()

    function(expect_same_files a b what)
        execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/${a}" "${WORK_DIR}/${b}"
                        RESULT_VARIABLE differ)
        if(differ)
            message(FATAL_ERROR "${what}: ${a} and ${b} differ")
        endif()
    endfunction()

    # The run rows of every planner block of an OMPL benchmark log, one line per run, with the values of the
    # properties named in `masked` replaced by "*". Semicolons become "|" (CMake lists split at them).
    function(masked_run_rows log out_var)
        file(READ "${WORK_DIR}/${log}" text)
        string(REPLACE ";" "|" text "${text}")
        string(REPLACE "\n" ";" lines "${text}")
        set(rows "")
        set(names "")
        set(state scan)
        foreach(line IN LISTS lines)
            if(state STREQUAL "reading_names")
                string(REGEX REPLACE " [A-Z]+$" "" name "${line}")
                list(APPEND names "${name}")
                math(EXPR remaining "${remaining} - 1")
                if(remaining EQUAL 0)
                    set(state reading_count)
                endif()
            elseif(state STREQUAL "reading_count" AND line MATCHES "^([0-9]+) runs$")
                set(remaining ${CMAKE_MATCH_1})
                set(state reading_rows)
                if(remaining EQUAL 0)
                    set(state scan)
                endif()
            elseif(state STREQUAL "reading_rows")
                string(REGEX REPLACE "\\| ?$" "" line "${line}")
                string(REPLACE "| " ";" values "${line}")
                set(masked_values "")
                set(k 0)
                foreach(value IN LISTS values)
                    list(GET names ${k} name)
                    if(name MATCHES "time|memory")
                        set(value "*")
                    endif()
                    list(APPEND masked_values "${name}=${value}")
                    math(EXPR k "${k} + 1")
                endforeach()
                list(JOIN masked_values ", " row)
                string(APPEND rows "${row}\n")
                math(EXPR remaining "${remaining} - 1")
                if(remaining EQUAL 0)
                    set(state scan)
                endif()
            elseif(line MATCHES "^([0-9]+) properties for each run$")
                set(remaining ${CMAKE_MATCH_1})
                set(names "")
                set(state reading_names)
            endif()
        endforeach()
        set(${out_var} "${rows}" PARENT_SCOPE)
    endfunction()

    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")

    if(MODE STREQUAL "plan")
        foreach(sampler random curated conv-all)
            foreach(run a b)
                run_tool(plan_${sampler}_${run} "${PLAN}" --world Explore --planner dirt --sampler ${sampler} --seed 11
                         --iterations 1500 --quiet --tree ${sampler}_${run}.graphml --path ${sampler}_${run}.txt)
            endforeach()
            expect_same_files(${sampler}_a.graphml ${sampler}_b.graphml "planner data of DIRT-${sampler}, seed 11")
            if(EXISTS "${WORK_DIR}/${sampler}_a.txt" OR EXISTS "${WORK_DIR}/${sampler}_b.txt")
                expect_same_files(${sampler}_a.txt ${sampler}_b.txt "solution path of DIRT-${sampler}, seed 11")
            endif()
        endforeach()
        run_tool(plan_other_seed "${PLAN}" --world Explore --planner dirt --sampler random --seed 12 --iterations 1500
                 --quiet --tree random_seed12.graphml)
        execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/random_a.graphml"
                                "${WORK_DIR}/random_seed12.graphml" RESULT_VARIABLE differ)
        if(NOT differ)
            message(FATAL_ERROR "seeds 11 and 12 gave the same tree: the comparison above proves nothing")
        endif()
    elseif(MODE STREQUAL "benchmark")
        foreach(run a b)
            run_tool(benchmark_${run} "${BENCHMARK}" --world Greedy --planners dirt --sampler random,fc-all --runs 3
                     --iterations 1500 --seed 5 --log ${run}.log)
            masked_run_rows(${run}.greedy.dirt.log rows_${run})
        endforeach()
        if(rows_a STREQUAL "")
            message(FATAL_ERROR "no run rows found in a.greedy.dirt.log")
        endif()
        string(REGEX MATCHALL "\n" row_ends "${rows_a}")
        list(LENGTH row_ends row_count)
        if(NOT row_count EQUAL 6)
            message(FATAL_ERROR "expected 6 runs (2 planners x 3) in a.greedy.dirt.log, found ${row_count}:\n${rows_a}")
        endif()
        if(NOT rows_a STREQUAL rows_b)
            message(FATAL_ERROR "the two processes' run rows differ\n--- a\n${rows_a}--- b\n${rows_b}")
        endif()
    else()
        message(FATAL_ERROR "unknown MODE '${MODE}'")
    endif()
    return()
endif()

# ---- Declaring the tests ---------------------------------------------------------------------------------------

# determinism_<mode>_across_processes, for each tool that is built: MODE=<mode>, the tool as -D<variable>.
foreach(mode_variable_tool plan:PLAN:ompl_dirt_plan benchmark:BENCHMARK:ompl_dirt_benchmark)
    string(REPLACE ":" ";" parts ${mode_variable_tool})
    list(GET parts 0 mode)
    list(GET parts 1 variable)
    list(GET parts 2 tool)
    if(TARGET ${tool})
        add_test(NAME determinism_${mode}_across_processes
                 COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -D${variable}=$<TARGET_FILE:${tool}>
                         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/determinism/${mode} -P ${CMAKE_CURRENT_LIST_FILE})
        set_tests_properties(determinism_${mode}_across_processes PROPERTIES LABELS determinism TIMEOUT 120)
    endif()
endforeach()
