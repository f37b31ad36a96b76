# Tests of ompl_dirt_benchmark and ompl_dirt_report (label: benchmark). This file has two roles:
# - included by tests/CMakeLists.txt, it declares the tests;
# - run as `cmake -DMODE=... -P BenchmarkTests.cmake`, it is the test itself:
#     MODE=pipeline: a quick benchmark on Greedy -> ompl_benchmark_statistics -> ompl_dirt_report, checking each
#       step's exit code and output, that the database holds the runs and seeds, that DIRT's runs are
#       reproducible from their seeds, that the Markdown tables (the maneuver outcomes for DIRT only, summed over
#       its runs) and the SVG plots are written;
#     MODE=parameters: a quick benchmark with --param dirt.blossom_number=7 --param sst.selection_radius=0.5 writes
#       the values into each planner's block of the logs (and, with ompl_benchmark_statistics, into the
#       database's plannerConfigs) and into the experiment property "planner parameters"; RRT keeps its defaults;
#     MODE=usage_error: TOOL with ARGS ('|'-separated) must exit 2 with one stderr line
#       "<tool>: error: <problem>" matching EXPECT_ERROR. SETUP=empty_file|text_file writes input.db first.
# Each test works in its own directory under the build tree, emptied first.

if(CMAKE_SCRIPT_MODE_FILE)
    function(run_step name)
        cmake_parse_arguments(PARSE_ARGV 1 step "" "" "COMMAND")
        execute_process(COMMAND ${step_COMMAND} WORKING_DIRECTORY "${WORK_DIR}"
                        RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
        set(step_report "${name}: ${step_COMMAND}\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
        if(NOT code STREQUAL "0")
            message(FATAL_ERROR "${name} failed\n${step_report}")
        endif()
        set(step_output "${out}" PARENT_SCOPE)
        set(step_report "${step_report}" PARENT_SCOPE)
    endfunction()

    function(expect_match text regex what)
        if(NOT text MATCHES "${regex}")
            message(FATAL_ERROR "${what}: no match for '${regex}' in\n${text}")
        endif()
    endfunction()

    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")

    if(MODE STREQUAL "pipeline")
        # 1. The benchmark: 2 runs of each planner on Greedy, DIRT with 2000 iterations.
        run_step(benchmark COMMAND "${BENCHMARK}" --quick --runs 2 --iterations 2000 --world Greedy --log quick.log)
        expect_match("${step_output}" "DIRT-Random +[0-2]/2" "benchmark summary")
        expect_match("${step_output}" "SST +[0-2]/2" "benchmark summary")
        expect_match("${step_output}" "RRT +[0-2]/2" "benchmark summary")
        expect_match("${step_output}" "machine: .*OMPL 1\\.5\\.2.*build " "benchmark machine line")
        expect_match("${step_output}" "logs: [^\n]*quick\\.greedy\\.dirt\\.log [^\n]*quick\\.greedy\\.sst-rrt\\.log"
                     "benchmark log paths")
        set(logs quick.greedy.dirt.log quick.greedy.sst-rrt.log)
        foreach(log ${logs})
            if(NOT EXISTS "${WORK_DIR}/${log}")
                message(FATAL_ERROR "no log ${log}\n${step_report}")
            endif()
        endforeach()

        # 2. OMPL's own tool loads the logs.
        run_step(statistics COMMAND "${STATISTICS}" -d quick.db ${logs})
        if(NOT EXISTS "${WORK_DIR}/quick.db")
            message(FATAL_ERROR "ompl_benchmark_statistics wrote no database\n${step_report}")
        endif()
        if(SQLITE3)
            # Every run of the three planners, each with its seed and DIRT-style statistics; run k has seed 1000+k.
            run_step(count_runs COMMAND "${SQLITE3}" quick.db
                     "SELECT count(*), count(run_seed), count(first_solution_iterations) FROM runs")
            expect_match("${step_output}" "^6\\|6\\|6\n" "runs in the database")
            string(CONCAT dirt_seeds
                   "SELECT group_concat(run_seed) FROM (SELECT run_seed FROM runs JOIN plannerConfigs ON "
                   "plannerid = plannerConfigs.id WHERE plannerConfigs.name = 'control_DIRT-Random' ORDER BY runs.id)")
            run_step(seeds COMMAND "${SQLITE3}" quick.db "${dirt_seeds}")
            expect_match("${step_output}" "^1000,1001\n" "DIRT's run seeds")

            # 3. Run k of a seed is reproducible: DIRT again, same seeds, same iteration-determined results.
            run_step(benchmark_again COMMAND "${BENCHMARK}" --quick --runs 2 --iterations 2000 --world Greedy
                     --planners dirt --log again.log)
            run_step(statistics_again COMMAND "${STATISTICS}" -d again.db again.greedy.dirt.log)
            string(CONCAT dirt_results
                   "SELECT group_concat(r, ' ') FROM (SELECT first_solution_iterations || ':' || "
                   "best_solution_iterations || ':' || solution_duration || ':' || graph_states AS r FROM runs JOIN "
                   "plannerConfigs ON plannerid = plannerConfigs.id WHERE plannerConfigs.name = "
                   "'control_DIRT-Random' ORDER BY runs.id)")
            run_step(first_results COMMAND "${SQLITE3}" quick.db "${dirt_results}")
            set(first "${step_output}")
            run_step(second_results COMMAND "${SQLITE3}" again.db "${dirt_results}")
            if(NOT first STREQUAL step_output OR first STREQUAL "\n")
                message(FATAL_ERROR "DIRT runs with the same seeds differ:\n${first}${step_output}")
            endif()
        endif()

        # 4. The report: the paper's table, the DIRT row, and the plots.
        run_step(report COMMAND "${REPORT}" quick.db --markdown quick.md --plots plots)
        file(READ "${WORK_DIR}/quick.md" markdown)
        if(NOT markdown STREQUAL step_output)
            message(FATAL_ERROR "the Markdown file differs from what the report printed\n${step_report}")
        endif()
        string(CONCAT header "| Planner | NumSolns | FirstSolnIters | FirstSolnCost | FinalSolnIters | FinalSolnCost |"
                             " median time to first solution (s) | iterations/s |")
        string(FIND "${markdown}" "${header}" at)
        if(at LESS 0)
            message(FATAL_ERROR "no table header in the Markdown\n${markdown}")
        endif()
        expect_match("${markdown}" "## Greedy" "report")
        # NumSolns, then four numbers: DIRT reports all of the paper's columns.
        set(cell " [0-9.]+ \\|")
        expect_match("${markdown}" "\n\\| DIRT-Random \\| [0-2]/2 \\|${cell}${cell}${cell}${cell}" "report")
        expect_match("${markdown}" "\n\\| SST \\| [0-2]/2 \\|" "report")
        expect_match("${markdown}" "\n\\| RRT \\| [0-2]/2 \\|" "report")
        foreach(svg greedy_best_cost.svg greedy_success.svg)
            if(NOT EXISTS "${WORK_DIR}/plots/${svg}")
                message(FATAL_ERROR "no plot plots/${svg}\n${step_report}")
            endif()
            file(READ "${WORK_DIR}/plots/${svg}" picture)
            expect_match("${picture}" "^<\\?xml[^\n]*\n<svg .*<polyline .*DIRT-Random.*</svg>\n$" "${svg}")
            expect_match("${markdown}" "\\(plots/${svg}\\)" "plot link")
        endforeach()

        # 5. The maneuver outcomes: a row per edge kind for DIRT, none for SST and RRT, which log no edge columns.
        string(CONCAT outcomes_header "| Planner | Edges | Accepted | Collision | Pruned | Branch and bound |"
                                      " Collision fraction |")
        string(FIND "${markdown}" "${outcomes_header}" at)
        if(at LESS 0)
            message(FATAL_ERROR "no maneuver outcomes table in the Markdown\n${markdown}")
        endif()
        string(SUBSTRING "${markdown}" ${at} -1 outcomes)
        string(FIND "${outcomes}" "\n\n" end)
        string(SUBSTRING "${outcomes}" 0 ${end} outcomes)
        set(count " [0-9]+ \\|")
        set(counts "${count}${count}${count}${count}")
        expect_match("${outcomes}" "\n\\| DIRT-Random \\| informed \\|${counts} ([01]\\.[0-9]+|N/A) \\|"
                     "maneuver outcomes")
        expect_match("${outcomes}" "\n\\| DIRT-Random \\| random \\|${counts} [01]\\.[0-9]+ \\|" "maneuver outcomes")
        if(outcomes MATCHES "SST|RRT")
            message(FATAL_ERROR "maneuver outcomes of planners that report none:\n${outcomes}")
        endif()
        if(SQLITE3)
            string(CONCAT random_edges
                   "SELECT sum(random_edges_accepted) || ' | ' || sum(random_edges_collision) || ' | ' || "
                   "sum(random_edges_pruned) || ' | ' || sum(random_edges_branch_and_bound) FROM runs JOIN "
                   "plannerConfigs ON plannerid = plannerConfigs.id WHERE plannerConfigs.name = 'control_DIRT-Random'")
            run_step(random_edges COMMAND "${SQLITE3}" quick.db "${random_edges}")
            string(STRIP "${step_output}" sums)
            string(FIND "${outcomes}" "| DIRT-Random | random | ${sums} |" at)
            if(at LESS 0)
                message(FATAL_ERROR "the random edges are not the sums over DIRT's runs (${sums}):\n${outcomes}")
            endif()
        endif()
        # Without any DIRT run, the table is left out.
        run_step(statistics_timed COMMAND "${STATISTICS}" -d timed.db quick.greedy.sst-rrt.log)
        run_step(report_timed COMMAND "${REPORT}" timed.db)
        expect_match("${step_output}" "\n\\| SST \\| [0-2]/2 \\|" "report without DIRT")
        if(step_output MATCHES "Maneuver outcomes")
            message(FATAL_ERROR "a maneuver outcomes table without DIRT runs\n${step_report}")
        endif()
    elseif(MODE STREQUAL "parameters")
        run_step(benchmark COMMAND "${BENCHMARK}" --quick --runs 1 --iterations 300 --world Greedy --log params.log
                 --param dirt.blossom_number=7 --param sst.selection_radius=0.5 --param dirt.pruning=false)
        file(READ "${WORK_DIR}/params.greedy.dirt.log" dirt_log)
        file(READ "${WORK_DIR}/params.greedy.sst-rrt.log" timed_log)
        # The planner's block ("control_<name>", "<N> common properties", "<name> = <value>" lines) is what
        # ompl_benchmark_statistics stores as the planner configuration.
        set(block "[0-9]+ common properties\n([a-z_]+ = [^\n]*\n)*")
        expect_match("${dirt_log}" "\ncontrol_DIRT-Random\n${block}blossom_number = 7\n" "DIRT's logged parameters")
        expect_match("${dirt_log}" "\ncontrol_DIRT-Random\n${block}pruning = 0\n" "DIRT's logged parameters")
        expect_match("${dirt_log}" "\nplanner parameters TEXT = dirt\\.blossom_number=7, dirt\\.pruning=0\n"
                     "DIRT experiment property")
        expect_match("${timed_log}" "\ncontrol_SST\n${block}selection_radius = 0\\.5\n" "SST's logged parameters")
        expect_match("${timed_log}" "\ncontrol_RRT\n${block}goal_bias = 0\\.05\n" "RRT's default parameters")
        expect_match("${timed_log}" "\nplanner parameters TEXT = sst\\.selection_radius=0\\.5\n"
                     "SST/RRT experiment property")
        if(STATISTICS AND SQLITE3)
            run_step(statistics COMMAND "${STATISTICS}" -d params.db params.greedy.dirt.log params.greedy.sst-rrt.log)
            string(CONCAT configs "SELECT name FROM plannerConfigs WHERE settings LIKE '%blossom_number = 7%' OR "
                                  "settings LIKE '%selection_radius = 0.5%' ORDER BY name")
            run_step(configs COMMAND "${SQLITE3}" params.db "${configs}")
            expect_match("${step_output}" "^control_DIRT-Random\ncontrol_SST\n$" "plannerConfigs")
            run_step(experiments COMMAND "${SQLITE3}" params.db "SELECT plannerparameters FROM experiments ORDER BY id")
            expect_match("${step_output}" "^dirt\\.blossom_number=7, dirt\\.pruning=0\nsst\\.selection_radius=0\\.5\n$"
                         "experiments.plannerparameters")
        endif()
    elseif(MODE STREQUAL "usage_error")
        if(SETUP STREQUAL "empty_file")
            file(WRITE "${WORK_DIR}/input.db" "")  # an empty SQLite database: no tables
        elseif(SETUP STREQUAL "text_file")
            file(WRITE "${WORK_DIR}/input.db" "Experiment Greedy\nnot a database\n")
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
    else()
        message(FATAL_ERROR "BenchmarkTests.cmake: unknown MODE '${MODE}'")
    endif()
    return()
endif()

# ---- Declaring the tests ---------------------------------------------------------------------------------------

if(NOT TARGET ompl_dirt_benchmark OR NOT TARGET ompl_dirt_report)
    return()
endif()
find_program(OMPL_DIRT_BENCHMARK_STATISTICS ompl_benchmark_statistics HINTS /usr/bin
             DOC "OMPL's log-to-SQLite tool (Debian package ompl-demos)")
find_program(OMPL_DIRT_SQLITE3 sqlite3 DOC "SQLite's command-line shell, to inspect benchmark databases")
set(ompl_dirt_benchmark_script ${CMAKE_CURRENT_LIST_FILE})

if(OMPL_DIRT_BENCHMARK_STATISTICS)
    add_test(NAME benchmark_quick_pipeline
             COMMAND ${CMAKE_COMMAND} -DMODE=pipeline -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                     -DREPORT=$<TARGET_FILE:ompl_dirt_report> -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS}
                     -DSQLITE3=${OMPL_DIRT_SQLITE3} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/pipeline
                     -P ${ompl_dirt_benchmark_script})
    set_tests_properties(benchmark_quick_pipeline PROPERTIES LABELS benchmark TIMEOUT 120)
else()
    message(STATUS "ompl_benchmark_statistics not found (Debian package ompl-demos): benchmark_quick_pipeline skipped")
endif()

add_test(NAME benchmark_parameters
         COMMAND ${CMAKE_COMMAND} -DMODE=parameters -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                 -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS} -DSQLITE3=${OMPL_DIRT_SQLITE3}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/parameters -P ${ompl_dirt_benchmark_script})
set_tests_properties(benchmark_parameters PROPERTIES LABELS benchmark TIMEOUT 60)

# ompl_dirt_benchmark_usage_test(<name> <tool target> <stderr regex> [SETUP empty_file|text_file] ARGS <arg>...)
function(ompl_dirt_benchmark_usage_test name target error)
    cmake_parse_arguments(PARSE_ARGV 3 test "" "SETUP" "ARGS")
    string(REPLACE ";" "|" joined_args "${test_ARGS}")
    add_test(NAME benchmark_${name}
             COMMAND ${CMAKE_COMMAND} -DMODE=usage_error -DTOOL=$<TARGET_FILE:${target}> "-DARGS=${joined_args}"
                     "-DEXPECT_ERROR=${error}" -DSETUP=${test_SETUP}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/${name} -P ${ompl_dirt_benchmark_script})
    set_tests_properties(benchmark_${name} PROPERTIES LABELS benchmark TIMEOUT 30)
endfunction()

ompl_dirt_benchmark_usage_test(zero_runs ompl_dirt_benchmark "--runs: '0'" ARGS --runs 0)
ompl_dirt_benchmark_usage_test(unknown_planner ompl_dirt_benchmark "'prm'" ARGS --planners dirt,prm)
ompl_dirt_benchmark_usage_test(unknown_sampler ompl_dirt_benchmark "--sampler: unknown sampler 'foo'"
                               ARGS --sampler foo)
ompl_dirt_benchmark_usage_test(unknown_world ompl_dirt_benchmark "no_such\\.world" ARGS --world no_such.world)
ompl_dirt_benchmark_usage_test(no_budget_without_dirt ompl_dirt_benchmark "--budget" ARGS --planners sst)
ompl_dirt_benchmark_usage_test(log_directory ompl_dirt_benchmark "no_such_dir" ARGS --log no_such_dir/out.log)
ompl_dirt_benchmark_usage_test(param_unknown_planner ompl_dirt_benchmark
                               "--param: 'bogus\\.x=1' names no planner \\(expected dirt\\.NAME=VALUE"
                               ARGS --param bogus.x=1)
ompl_dirt_benchmark_usage_test(param_unqualified ompl_dirt_benchmark "'blossom_number=7' names no planner"
                               ARGS --param blossom_number=7)
ompl_dirt_benchmark_usage_test(param_unknown_name ompl_dirt_benchmark
                               "parameter 'nosuch' for SST \\(valid: goal_bias, pruning_radius, selection_radius\\)"
                               ARGS --param sst.nosuch=1)
ompl_dirt_benchmark_usage_test(param_bad_value ompl_dirt_benchmark "DIRT's pruning: 'maybe' is not 0, 1, true or false"
                               ARGS --param dirt.pruning=maybe)
ompl_dirt_benchmark_usage_test(param_iterations_is_a_flag ompl_dirt_benchmark
                               "DIRT's max_iterations is set by --iterations" ARGS --param dirt.max_iterations=10)
ompl_dirt_benchmark_usage_test(param_planner_not_run ompl_dirt_benchmark "is for rrt, but --planners runs dirt, sst"
                               ARGS --planners dirt,sst --param rrt.goal_bias=0.1)
ompl_dirt_benchmark_usage_test(report_missing_db ompl_dirt_report "no database 'missing\\.db'" ARGS missing.db)
ompl_dirt_benchmark_usage_test(report_empty_db ompl_dirt_report "not an ompl_benchmark_statistics database"
                               SETUP empty_file ARGS input.db)
ompl_dirt_benchmark_usage_test(report_text_file ompl_dirt_report "not an ompl_benchmark_statistics database"
                               SETUP text_file ARGS input.db)
ompl_dirt_benchmark_usage_test(report_no_db ompl_dirt_report "no database given" ARGS --plots out)

# A database from a --quick run under load, whose best-cost plot has a y range of a rounding error: the tick loop
# once never ended there. The report must finish and draw both plots.
add_test(NAME report_near_equal_costs
         COMMAND $<TARGET_FILE:ompl_dirt_report> ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/report_near_equal_costs.db
                 --plots ${CMAKE_CURRENT_BINARY_DIR}/report_near_equal_costs)
set_tests_properties(report_near_equal_costs PROPERTIES LABELS benchmark TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "greedy_best_cost\\.svg")
