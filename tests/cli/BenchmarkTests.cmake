# Tests of ompl_dirt_benchmark and ompl_dirt_report (label: benchmark). This file has two roles:
# - included by tests/CMakeLists.txt, it declares the tests;
# - run as `cmake -DMODE=... -P BenchmarkTests.cmake`, it is the test itself:
#     MODE=pipeline: a quick benchmark on Greedy -> ompl_benchmark_statistics -> ompl_dirt_report, checking each
#       step's exit code and output, that the database holds the runs and seeds and DIRT's peak resident memory,
#       that DIRT's runs are reproducible from their seeds, that the Markdown tables (the maneuver outcomes for
#       DIRT only, summed over its runs) and the best cost over time (a cell "mean / median (solved/runs)" per
#       planner and time, the solved counts never falling) are written, and scripts/benchmark_frame.py --plots
#       draws the SVG plots, the best-cost plot with its bands, and links them in the Markdown; the column
#       "propagation steps/s" is there exactly when the database's DIRT runs have "propagations";
#     MODE=parameters: a quick benchmark with --param dirt.blossom_number=7 --param sst.selection_radius=0.5 writes
#       the values into each planner's block of the logs (and, with ompl_benchmark_statistics, into the
#       database's plannerConfigs) and into the experiment property "planner parameters"; RRT keeps its defaults;
#     MODE=time_budget: --time-budget gives every planner (DIRT in two --dirt-config configurations, the two SSTs, RRT)
#       the same wall time in one experiment and log: each planner's name carries its configuration, the log the
#       budget, every run its propagation steps, and DIRT no iteration budget;
#     MODE=report_data: ompl_dirt_report and the plots on a shipped database DB (tests/cli/data), CASE=old (no column
#       runs.propagations: the main table as before, the best cost over time) or CASE=propagations (the column,
#       N/A for a planner without values, left out when no run has one; the exact best cost over time, also
#       for runs without first and best solution columns, whose final solution holds from the end of the run).
#     MODE=resume: a quick benchmark (20000 DIRT iterations) killed with SIGKILL three times (once DIRT's partial
#       log exists, once SST's does, and just after the next --resume read SST's; KillWhen.sh waits for these files)
#       and resumed each time with --resume ends with logs that hold every run once (seeds 1000 to 1002 per planner)
#       and no partial log; in the database of ompl_benchmark_statistics its DIRT runs equal an uninterrupted run's
#       in every column but the times and the memory;
#     MODE=interrupt: SIGINT during DIRT's runs leaves the valid partial log of those finished, which
#       ompl_benchmark_statistics loads, and exit code 130 with a line naming it and --resume; --resume with another
#       --runs or --seed is refused naming the difference; SIGTERM during the resumed run also stops with 130, and
#       --resume then finishes.
# The benchmark's usage errors are ompl_dirt_usage_test()s (UsageErrorTest.cmake), the report's are in
# tests/report/test_report.py.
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

    # The text of `markdown` from its line starting with `title` to the next blank line after the table.
    function(markdown_section markdown title out)
        string(FIND "${markdown}" "\n${title}" at)
        if(at LESS 0)
            message(FATAL_ERROR "no '${title}' in the Markdown\n${markdown}")
        endif()
        string(SUBSTRING "${markdown}" ${at} -1 section)
        string(FIND "${section}" "|\n\n" end)
        string(SUBSTRING "${section}" 0 ${end} section)
        set(${out} "${section}|\n" PARENT_SCOPE)
    endfunction()

    # Checks the best cost over time in `markdown`: a header with a column per time from 0.01 s on, and per
    # planner a row with a cell "mean / median (solved/runs)" per time; the solved counts never fall over time,
    # and a mean is given exactly when some run is solved.
    function(expect_cost_over_time markdown runs)
        markdown_section("${markdown}" "Best cost over time: " table)
        if(NOT table MATCHES "\n\\| Planner \\| 0\\.01 s \\|( [0-9.]+ s \\|)*\n\\|---\\|(---:\\|)+\n")
            message(FATAL_ERROR "no header of the best cost over time:\n${table}")
        endif()
        string(REGEX MATCH "\n\\| Planner \\|[^\n]*" header "${table}")
        string(REGEX MATCHALL " s \\|" columns "${header}")
        list(LENGTH columns column_count)
        set(cost "(—|[0-9]+\\.[0-9][0-9])")
        set(row "")
        foreach(i RANGE 1 ${column_count})
            string(APPEND row " ${cost} / ${cost} \\([0-9]+/${runs}\\) \\|")
        endforeach()
        foreach(planner ${ARGN})
            if(NOT table MATCHES "\n\\| ${planner} \\|${row}\n")
                message(FATAL_ERROR "no row of ${column_count} cells for ${planner} in\n${table}")
            endif()
            string(REGEX MATCH "\n\\| ${planner} \\|[^\n]*" cells "${table}")
            string(REGEX MATCHALL "\\| [^|]+ \\([0-9]+/" cells "${cells}")
            set(before 0)
            foreach(cell ${cells})
                string(REGEX REPLACE "^\\| ([^ ]+) .*\\(([0-9]+)/$" "\\1;\\2" parts "${cell}")
                list(GET parts 0 mean)
                list(GET parts 1 solved)
                if(solved LESS before OR (solved EQUAL 0 AND NOT mean STREQUAL "—")
                   OR (solved GREATER 0 AND mean STREQUAL "—"))
                    message(FATAL_ERROR "implausible cell '${cell}' for ${planner} in\n${table}")
                endif()
                set(before ${solved})
            endforeach()
        endforeach()
    endfunction()

    string(CONCAT main_header "| Planner | NumSolns | FirstSolnIters | FirstSolnCost | FinalSolnIters | FinalSolnCost |"
                              " median time to first solution (s) | iterations/s |")
    # The plots of `db` (scripts/benchmark_frame.py FRAME run by PYTHON, matplotlib) into plots/, linked at the end of
    # the Markdown file `markdown`: Greedy's two SVGs with DIRT-Random's line, the best-cost one with its caption
    # and, when `with_band` is true, DIRT-Random's band (the quartiles interpolate between runs, so with 2 runs a
    # band needs both solved).
    function(expect_plots db markdown with_band)
        run_step(plots COMMAND "${PYTHON}" "${FRAME}" "${db}" --plots plots --markdown "${markdown}")
        file(READ "${WORK_DIR}/${markdown}" text)
        foreach(svg greedy_best_cost.svg greedy_success.svg)
            if(NOT EXISTS "${WORK_DIR}/plots/${svg}")
                message(FATAL_ERROR "no plot plots/${svg}\n${step_report}")
            endif()
            file(READ "${WORK_DIR}/plots/${svg}" picture)
            expect_match("${picture}" "^<\\?xml[^\n]*\n.*<svg .*>DIRT-Random</text>.*</svg>\n$" "${svg}")
            expect_match("${text}" "\n## Plots\n.*\\(plots/${svg}\\)" "plot link")
        endforeach()
        file(READ "${WORK_DIR}/plots/greedy_best_cost.svg" picture)
        expect_match("${picture}" ">band: 25-75 % of the runs</text>" "greedy_best_cost.svg caption")
        if(with_band)
            expect_match("${picture}" "<g id=\"band-DIRT-Random\">[ \n]*(<defs>[ \n]*)?<path [^>]*d=\"M"
                         "greedy_best_cost.svg band")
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
            # DIRT's runs record the process's peak resident memory (MiB): a few MiB at least, far below a GiB.
            string(CONCAT dirt_memory
                   "SELECT count(*) FROM runs JOIN plannerConfigs ON plannerid = plannerConfigs.id WHERE "
                   "plannerConfigs.name = 'control_DIRT-Random' AND peak_resident_memory > 1 AND "
                   "peak_resident_memory < 1024")
            run_step(memory COMMAND "${SQLITE3}" quick.db "${dirt_memory}")
            expect_match("${step_output}" "^2\n" "DIRT's peak resident memory")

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
        run_step(report COMMAND "${REPORT}" quick.db --markdown quick.md)
        file(READ "${WORK_DIR}/quick.md" markdown)
        if(NOT markdown STREQUAL step_output)
            message(FATAL_ERROR "the Markdown file differs from what the report printed\n${step_report}")
        endif()
        set(both_solved FALSE)
        if(markdown MATCHES "\n\\| DIRT-Random \\| 2/2 \\|")
            set(both_solved TRUE)
        endif()
        expect_plots(quick.db quick.md ${both_solved})
        string(FIND "${markdown}" "${main_header}" at)
        if(at LESS 0)
            message(FATAL_ERROR "no table header in the Markdown\n${markdown}")
        endif()
        expect_match("${markdown}" "## Greedy" "report")
        # NumSolns, then four numbers: DIRT reports all of the paper's columns.
        set(cell " [0-9.]+ \\|")
        expect_match("${markdown}" "\n\\| DIRT-Random \\| [0-2]/2 \\|${cell}${cell}${cell}${cell}" "report")
        expect_match("${markdown}" "\n\\| SST \\| [0-2]/2 \\|" "report")
        expect_match("${markdown}" "\n\\| RRT \\| [0-2]/2 \\|" "report")

        # 4b. The best cost over time, and the propagation steps per second where DIRT's runs log them.
        expect_cost_over_time("${markdown}" 2 DIRT-Random SST RRT)
        if(SQLITE3)
            run_step(has_propagations COMMAND "${SQLITE3}" quick.db
                     "SELECT count(*) FROM pragma_table_info('runs') WHERE name = 'propagations'")
            set(dirt_propagations 0)
            if(step_output STREQUAL "1\n")
                string(CONCAT count_propagations
                       "SELECT count(propagations) FROM runs JOIN plannerConfigs ON plannerid = plannerConfigs.id "
                       "WHERE plannerConfigs.name = 'control_DIRT-Random'")
                run_step(dirt_propagations COMMAND "${SQLITE3}" quick.db "${count_propagations}")
                string(STRIP "${step_output}" dirt_propagations)
            endif()
            if(dirt_propagations GREATER 0)
                expect_match("${markdown}" "\\| iterations/s \\| propagation steps/s \\|\n"
                             "propagation steps/s column")
                expect_match("${markdown}" "\n\\| DIRT-Random \\| [0-2]/2 \\|[^\n]*\\| [0-9]+ \\| [0-9]+ \\|\n"
                             "DIRT's propagation steps/s")
            elseif(markdown MATCHES "propagation steps/s")
                message(FATAL_ERROR "a propagation steps/s column without DIRT propagations\n${markdown}")
            endif()
        endif()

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
    elseif(MODE STREQUAL "report_data")
        file(COPY "${DB}" DESTINATION "${WORK_DIR}")
        get_filename_component(db "${DB}" NAME)
        run_step(report COMMAND "${REPORT}" ${db} --markdown report.md)
        file(READ "${WORK_DIR}/report.md" markdown)
        if(NOT markdown STREQUAL step_output)
            message(FATAL_ERROR "the Markdown file differs from what the report printed\n${step_report}")
        endif()
        expect_plots(${db} report.md TRUE)
        if(CASE STREQUAL "old")
            # A database from before "propagations": the main table as it always was, the new table all the same.
            string(FIND "${markdown}" "${main_header}\n|---|---:|---:|---:|---:|---:|---:|---:|\n" at)
            if(at LESS 0 OR markdown MATCHES "propagation steps/s|Propagation steps/s")
                message(FATAL_ERROR "not the main table of a database without propagations\n${markdown}")
            endif()
            expect_cost_over_time("${markdown}" 2 DIRT-Random SST RRT)
            # Its runs end before 0.03 s: one column.
            markdown_section("${markdown}" "Best cost over time: " table)
            string(CONCAT expected "\n| Planner | 0.01 s |\n|---|---:|\n| DIRT-Random | 61.10 / — (1/2) |\n"
                                   "| SST | — / — (0/2) |\n| RRT | — / — (0/2) |\n")
            string(FIND "${table}" "${expected}" at)
            if(at LESS 0)
                message(FATAL_ERROR "expected the best cost over time${expected}in\n${table}")
            endif()
        elseif(CASE STREQUAL "propagations")
            # DIRT's runs all log propagations, one of SST's runs does, RRT's none. The rates are the totals over
            # the runs that have them by their total time: 189245 / 0.3427443 s and 9000 / 0.115101 s.
            expect_match("${markdown}" "${main_header} propagation steps/s \\|\n\\|---\\|(---:\\|)+\n" "header")
            expect_match("${markdown}" "\n\\| DIRT-Random \\| 3/3 \\|[^\n]* \\| 43764 \\| 552146 \\|\n" "DIRT")
            expect_match("${markdown}" "\n\\| SST \\| 3/3 \\|[^\n]* \\| 21703 \\| 78192 \\|\n" "SST")
            expect_match("${markdown}" "\n\\| RRT \\| 3/3 \\|[^\n]* \\| 59461 \\| N/A \\|\n" "RRT")
            expect_match("${markdown}" "Propagation steps/s: all propagation steps" "the column's note")
            # The runs end between 0.005 and 0.13 s, so at 0.1 s RRT's (all ended) and SST's (all at their final
            # solution) cells are their FinalSolnCost. RRT logs no progress: its values are its solution times.
            string(CONCAT expected_costs
                   "\n| Planner | 0.01 s | 0.03 s | 0.1 s |\n|---|---:|---:|---:|\n"
                   "| DIRT-Random | 61.10 / — (1/3) | 88.00 / 115.10 (2/3) | 70.20 / 67.20 (3/3) |\n"
                   "| SST | — / — (0/3) | — / — (0/3) | 168.07 / 166.00 (3/3) |\n"
                   "| RRT | 129.90 / — (1/3) | 189.20 / 248.50 (2/3) | 187.03 / 182.70 (3/3) |\n")
            markdown_section("${markdown}" "Best cost over time: " table)
            string(FIND "${table}" "${expected_costs}" at)
            if(at LESS 0)
                message(FATAL_ERROR "expected the best cost over time${expected_costs}in\n${table}")
            endif()
            set(three_cells " \\|[^|\n]+ \\|[^|\n]+ \\|[^|\n]+")
            expect_match("${markdown}" "\n\\| SST \\| 3/3${three_cells} \\| 168\\.07 \\|" "SST's FinalSolnCost")
            expect_match("${markdown}" "\n\\| RRT \\| 3/3${three_cells} \\| 187\\.03 \\|" "RRT's FinalSolnCost")
            if(SQLITE3)
                # Without first and best solution columns RRT's runs (which stop at their first solution) hold
                # their final solution from their end on: the same row. Without any value of "propagations" the
                # column is left out.
                configure_file("${WORK_DIR}/${db}" "${WORK_DIR}/stripped.db" COPYONLY)
                string(CONCAT strip
                       "UPDATE runs SET propagations = NULL; UPDATE runs SET first_solution_time = NULL, "
                       "first_solution_cost = NULL, best_solution_time = NULL, best_solution_cost = NULL WHERE "
                       "plannerid = (SELECT id FROM plannerConfigs WHERE name = 'control_RRT')")
                run_step(strip COMMAND "${SQLITE3}" stripped.db "${strip}")
                run_step(report_stripped COMMAND "${REPORT}" stripped.db)
                if(step_output MATCHES "propagation steps/s|Propagation steps/s")
                    message(FATAL_ERROR "a propagation steps/s column without values\n${step_report}")
                endif()
                set(rrt "\n| RRT | 129.90 / — (1/3) | 189.20 / 248.50 (2/3) | 187.03 / 182.70 (3/3) |\n")
                string(FIND "${step_output}" "${rrt}" at)
                if(at LESS 0)
                    message(FATAL_ERROR "RRT's runs without first and best solutions: no row${rrt}\n${step_report}")
                endif()
            endif()
        else()
            message(FATAL_ERROR "BenchmarkTests.cmake: unknown CASE '${CASE}'")
        endif()
    elseif(MODE STREQUAL "parameters")
        run_step(benchmark COMMAND "${BENCHMARK}" --quick --runs 1 --iterations 300 --world Greedy --log params.log
                 --param dirt.blossom_number=7 --param sst.selection_radius=0.5 --param dirt.pruning=false)
        file(READ "${WORK_DIR}/params.greedy.dirt.log" dirt_log)
        file(READ "${WORK_DIR}/params.greedy.sst-rrt.log" timed_log)
        # The planner's block ("control_<name>", "<N> common properties", "<name> = <value>" lines) is what
        # ompl_benchmark_statistics stores as the planner configuration.
        set(block "[0-9]+ common properties\n([a-z_]+ = [^\n]*\n)*")
        # A planner that differs from its defaults carries the difference in its name.
        set(dirt_name "control_DIRT-Random\\[blossom_number=7,pruning=0\\]")
        expect_match("${dirt_log}" "\n${dirt_name}\n${block}blossom_number = 7\n" "DIRT's logged parameters")
        expect_match("${dirt_log}" "\n${dirt_name}\n${block}pruning = 0\n" "DIRT's logged parameters")
        expect_match("${dirt_log}" "\nplanner parameters TEXT = dirt\\.blossom_number=7, dirt\\.pruning=0\n"
                     "DIRT experiment property")
        expect_match("${timed_log}" "\ncontrol_SST\\[selection_radius=0\\.5\\]\n${block}selection_radius = 0\\.5\n"
                     "SST's logged parameters")
        expect_match("${timed_log}" "\ncontrol_RRT\n${block}goal_bias = 0\\.05\n" "RRT's default parameters")
        expect_match("${timed_log}" "\nplanner parameters TEXT = sst\\.selection_radius=0\\.5\n"
                     "SST/RRT experiment property")
        if(STATISTICS AND SQLITE3)
            run_step(statistics COMMAND "${STATISTICS}" -d params.db params.greedy.dirt.log params.greedy.sst-rrt.log)
            string(CONCAT configs "SELECT name FROM plannerConfigs WHERE settings LIKE '%blossom_number = 7%' OR "
                                  "settings LIKE '%selection_radius = 0.5%' ORDER BY name")
            run_step(configs COMMAND "${SQLITE3}" params.db "${configs}")
            string(CONCAT names "^control_DIRT-Random\\[blossom_number=7,pruning=0\\]\n"
                                "control_SST\\[selection_radius=0\\.5\\]\n$")
            expect_match("${step_output}" "${names}" "plannerConfigs")
            run_step(experiments COMMAND "${SQLITE3}" params.db "SELECT plannerparameters FROM experiments ORDER BY id")
            expect_match("${step_output}" "^dirt\\.blossom_number=7, dirt\\.pruning=0\nsst\\.selection_radius=0\\.5\n$"
                         "experiments.plannerparameters")
        endif()
    elseif(MODE STREQUAL "config")
        # The shipped quick.cfg as it is: a line per run on stderr, logs named after the file.
        run_step(quick COMMAND "${BENCHMARK}" --config "${CONFIGS}/quick.cfg")
        expect_match("${step_report}"
                     "--- stderr\n\\[1/12\\] Greedy DIRT-Random run 0: Exact solution, [0-9.e-]+ s, cost [0-9.]+ s; ETA [0-9]+"
                     "the first run's progress line")
        expect_match("${step_report}" "\n\\[12/12\\] Greedy RRT run 2: [A-Za-z ]+, [0-9.e-]+ s, cost [^\n;]+\n---"
                     "the last run's progress line, without an ETA")
        foreach(log quick.greedy.dirt.log quick.greedy.sst-rrt.log)
            file(STRINGS "${WORK_DIR}/${log}" first_line LIMIT_COUNT 1)
            if(NOT first_line STREQUAL "OMPL version 1.5.2")
                message(FATAL_ERROR "${log} begins with '${first_line}', not 'OMPL version 1.5.2'")
            endif()
            file(READ "${WORK_DIR}/${log}" text)
            expect_match("${text}" "\nompl_dirt version TEXT = [0-9]+\\.[0-9]+\\.[0-9]+\n"
                         "${log}: ompl_dirt's version")
            expect_match("${text}" "\nconfiguration file TEXT = [^\n]*quick\\.cfg\n" "${log}: the configuration file")
            expect_match("${text}" "\nConfiguration file [^\n]*quick\\.cfg:\n# A short benchmark[^|]*\n\\[planner\\]\n"
                         "${log}: the configuration's text in the setup")
        endforeach()
        file(READ "${WORK_DIR}/quick.greedy.dirt.log" dirt_log)
        expect_match("${dirt_log}" "\ncontrol_DIRT-Curated\\[blossom_number=10\\]\n" "the second DIRT's name")
        # Both experiments of the world carry the same experiment properties, so that Planner Arena, which filters on
        # each property with one value, shows the runs of both; only the planners' parameters differ.
        set(property_line "^[a-z_ ]+ (TEXT|REAL|INTEGER) = ")
        file(STRINGS "${WORK_DIR}/quick.greedy.dirt.log" properties_dirt REGEX "${property_line}")
        file(STRINGS "${WORK_DIR}/quick.greedy.sst-rrt.log" properties_timed REGEX "${property_line}")
        list(FILTER properties_dirt EXCLUDE REGEX "^planner parameters ")
        list(FILTER properties_timed EXCLUDE REGEX "^planner parameters ")
        if(NOT properties_dirt STREQUAL properties_timed)
            message(FATAL_ERROR "the experiments of Greedy differ in their properties:\n${properties_dirt}\n"
                                "${properties_timed}")
        endif()
        expect_match("${properties_dirt}" "mean dirt time REAL = [0-9.e-]+;" "the DIRT experiment's mean time")
        # --resume over a finished benchmark of a configuration file reads its logs and writes the same ones.
        file(READ "${WORK_DIR}/quick.greedy.sst-rrt.log" timed_before)
        run_step(resume COMMAND "${BENCHMARK}" --config "${CONFIGS}/quick.cfg" --resume --quiet)
        expect_match("${step_output}" "resumed from quick\\.greedy\\.dirt\\.log: 6 of 6 runs finished" "the resume")
        file(READ "${WORK_DIR}/quick.greedy.sst-rrt.log" timed_after)
        if(NOT timed_before STREQUAL timed_after)
            message(FATAL_ERROR "--resume rewrote the finished quick.greedy.sst-rrt.log")
        endif()
        # The paper's configuration with flags over it: both worlds, every planner of the file, --quiet.
        run_step(paper COMMAND "${BENCHMARK}" --config "${CONFIGS}/paper.cfg" --runs 1 --iterations 1000 --quiet
                 --log paper.log)
        expect_match("${step_report}" "--- stderr\n---" "--quiet: nothing on stderr")
        file(READ "${WORK_DIR}/paper.explore.sst-sst-ompl-rrt.log" timed_log)
        foreach(name SST SST-OMPL RRT)
            expect_match("${timed_log}" "\ncontrol_${name}\n" "paper.cfg's ${name}")
        endforeach()
        file(READ "${WORK_DIR}/paper.greedy.dirt.log" paper_log)
        expect_match("${paper_log}" "\niteration budget INTEGER = 1000\n" "--iterations over the file's")
        foreach(name DIRT-Random DIRT-Curated)
            expect_match("${paper_log}" "\ncontrol_${name}\n" "paper.cfg's ${name}")
        endforeach()
        # Two world files without a name line: two experiments named after the files, not one "unnamed".
        set(world "format ompl_dirt_world 1\nbounds -10 -10 30 30\nstart 0 0 0 0 0\ngoal 20 20 0.5\nbox 10 10 3 3\n")
        file(MAKE_DIRECTORY "${WORK_DIR}/a" "${WORK_DIR}/b")
        file(WRITE "${WORK_DIR}/a/left.world" "${world}")
        file(WRITE "${WORK_DIR}/b/left.world" "${world}")
        run_step(unnamed COMMAND "${BENCHMARK}" --runs 1 --iterations 300 --planners dirt --world a/left.world
                 b/left.world --log unnamed.log --quiet)
        if(STATISTICS AND SQLITE3)
            run_step(statistics COMMAND "${STATISTICS}" -d config.db quick.greedy.dirt.log quick.greedy.sst-rrt.log
                     unnamed.left.dirt.log unnamed.left-2.dirt.log)
            string(CONCAT query "SELECT name, version, ompl_dirtversion, configurationfile LIKE '%quick.cfg' "
                                "FROM experiments ORDER BY id")
            run_step(experiments COMMAND "${SQLITE3}" config.db "${query}")
            set(version "OMPL 1\\.5\\.2\\|[0-9.]+")
            expect_match("${step_output}" "^Greedy\\|${version}\\|1\nGreedy\\|${version}\\|1\n" "experiments of quick.cfg")
            expect_match("${step_output}" "\nleft\\|${version}\\|\nleft-2\\|${version}\\|\n$"
                         "experiments of two unnamed world files")
            run_step(setup COMMAND "${SQLITE3}" config.db
                     "SELECT count(*) FROM experiments WHERE setup LIKE '%[planner]%dirt.blossom_number = 10%'")
            expect_match("${step_output}" "^2\n$" "the configuration's text in experiments.setup")
        endif()
    elseif(MODE STREQUAL "time_budget")
        run_step(benchmark COMMAND "${BENCHMARK}" --runs 2 --time-budget 0.05 --world Greedy
                 --dirt-config default,parity
                 --planners dirt,sst,sst-ompl,rrt --log tb.log)
        set(log_file "${WORK_DIR}/tb.greedy.dirt-sst-sst-ompl-rrt.log")
        if(NOT EXISTS "${log_file}")
            message(FATAL_ERROR "no single log ${log_file}\n${step_report}")
        endif()
        file(READ "${log_file}" log)
        string(CONCAT parity "DIRT-Random\\[state_cost_selection=0,informed_sampling=0,goal_truncation=0,"
                             "goal_pruning_exemption=0,heuristic_speed=1\\]")
        foreach(name "DIRT-Random" "${parity}" "SST" "SST-OMPL" "RRT")
            expect_match("${log}" "\ncontrol_${name}\n[0-9]+ common properties\n" "planner ${name}")
        endforeach()
        expect_match("${log}" "\ntime budget REAL = 0\\.05\n" "the budget")
        expect_match("${log}" "\ngoal_pruning_exemption = 0\n" "the parity configuration")
        expect_match("${log}" "\nmax_iterations = 0\n" "DIRT without an iteration budget")
        expect_match("${log}" "\npropagations INTEGER\n" "the propagation steps")
        expect_match("${step_output}" "SST-OMPL +2/2|SST-OMPL +[01]/2" "the summary")
    elseif(MODE STREQUAL "plot_errors")
        # `args` of scripts/benchmark_frame.py (env: `environment`, a list of NAME=VALUE) ends with exit status
        # `expected`, one line on stderr matching `regex`, and no plot.
        function(expect_plot_error what environment expected regex)
            execute_process(COMMAND ${CMAKE_COMMAND} -E env ${environment} "${PYTHON}" "${FRAME}" ${ARGN}
                            WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                            ERROR_VARIABLE err)
            set(report "${what}: ${ARGN}\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
            if(NOT code STREQUAL "${expected}" OR NOT err MATCHES "^benchmark_frame\\.py: error: ${regex}\n$")
                message(FATAL_ERROR "${what}: not exit status ${expected} and one line '${regex}'\n${report}")
            endif()
            file(GLOB plots "${WORK_DIR}/plots/*")
            if(plots)
                message(FATAL_ERROR "${what}: plots written: ${plots}\n${report}")
            endif()
        endfunction()
        expect_plot_error("a text file" "" 2 "[^\n]*bad_value\\.cfg: file is not a database"
                          "${DATA}/configs/bad_value.cfg" --plots plots)
        # A database whose runs are deleted.
        file(COPY "${DATA}/report_propagations.db" DESTINATION "${WORK_DIR}")
        execute_process(COMMAND "${PYTHON}" -c
                        "import sqlite3, sys\nc = sqlite3.connect(sys.argv[1])\nc.execute('DELETE FROM runs')
c.commit()"
                        "${WORK_DIR}/report_propagations.db" COMMAND_ERROR_IS_FATAL ANY)
        expect_plot_error("no runs" "" 2 "report_propagations\\.db: holds no benchmark runs" report_propagations.db
                          --plots plots)
        # A matplotlib that fails to import, before the installed one on the path.
        file(WRITE "${WORK_DIR}/no_matplotlib/matplotlib/__init__.py"
             "raise ImportError(\"No module named 'matplotlib'\")\n")
        file(COPY "${DATA}/report_propagations.db" DESTINATION "${WORK_DIR}/full")
        expect_plot_error("no matplotlib" "PYTHONPATH=${WORK_DIR}/no_matplotlib" 1
                          "the plots need matplotlib \\(Debian: python3-matplotlib\\): No module named 'matplotlib'"
                          full/report_propagations.db --plots plots)
        # Not an error: an experiment without a solved run still gets both plots (a time axis without a line).
        execute_process(COMMAND "${PYTHON}" -c
                        "import sqlite3, sys; c = sqlite3.connect(sys.argv[1])\nc.execute('UPDATE runs SET solved = 0')
c.execute('DELETE FROM progress')\nc.commit()" "${WORK_DIR}/full/report_propagations.db" COMMAND_ERROR_IS_FATAL ANY)
        run_step(unsolved_plots COMMAND "${PYTHON}" "${FRAME}" full/report_propagations.db --plots unsolved)
        foreach(svg greedy_best_cost.svg greedy_success.svg)
            file(SIZE "${WORK_DIR}/unsolved/${svg}" size)
            if(NOT size GREATER 0)
                message(FATAL_ERROR "unsolved/${svg} is empty\n${step_report}")
            endif()
        endforeach()
    elseif(MODE STREQUAL "resume" OR MODE STREQUAL "interrupt")
        # signal_when(<signal> <glob> <regex> <expected exit code> <arg>...): the benchmark with <arg>..., sent
        # <signal> once a file matching <glob> holds a line matching <regex>; sets signalled_output/_error.
        function(signal_when signal pattern regex code)
            execute_process(COMMAND "${BASH}" "${KILL_WHEN}" ${signal} "${pattern}" "${regex}" -- "${BENCHMARK}" ${ARGN}
                            WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE helper OUTPUT_VARIABLE out
                            ERROR_VARIABLE err)
            file(READ "${WORK_DIR}/KillWhen.out" tool_out)
            file(READ "${WORK_DIR}/KillWhen.err" tool_err)
            if(NOT helper EQUAL 0 OR NOT out STREQUAL "signalled: exit code ${code}\n")
                message(FATAL_ERROR "SIG${signal} when ${pattern} held '${regex}': ${out}${err}\n"
                                    "--- stdout\n${tool_out}--- stderr\n${tool_err}---")
            endif()
            set(signalled_output "${tool_out}" PARENT_SCOPE)
            set(signalled_error "${tool_err}" PARENT_SCOPE)
        endfunction()

        # The files of WORK_DIR matching `glob`, for checking that no partial or temporary log is left.
        function(expect_no_files glob)
            file(GLOB left RELATIVE "${WORK_DIR}" "${WORK_DIR}/${glob}")
            if(left)
                message(FATAL_ERROR "left behind: ${left}")
            endif()
        endfunction()

        # The runs of a database with everything but the time and memory columns, DIRT's or all planners' seeds.
        function(dirt_rows db out)
            string(CONCAT columns "SELECT group_concat(name) FROM pragma_table_info('runs') WHERE name NOT IN ('id', "
                                  "'experimentid', 'time', 'memory', 'peak_resident_memory', 'planning_time', "
                                  "'first_solution_time', 'best_solution_time')")
            run_step(columns COMMAND "${SQLITE3}" ${db} "${columns}")
            string(STRIP "${step_output}" columns)
            string(CONCAT rows "SELECT ${columns} FROM runs JOIN plannerConfigs ON plannerid = plannerConfigs.id "
                               "WHERE plannerConfigs.name = 'control_DIRT-Random' ORDER BY runs.id")
            run_step(dirt_rows COMMAND "${SQLITE3}" ${db} "${rows}")
            set(${out} "${step_output}" PARENT_SCOPE)
        endfunction()
        string(CONCAT seeds_per_planner
               "SELECT plannerConfigs.name || ': ' || group_concat(run_seed) FROM (SELECT * FROM runs ORDER BY id) "
               "AS r JOIN plannerConfigs ON r.plannerid = plannerConfigs.id GROUP BY plannerConfigs.name ORDER BY "
               "plannerConfigs.name")
        string(CONCAT all_seeds "^control_DIRT-Random: 1000,1001,1002\ncontrol_RRT: 1000,1001,1002\n"
                                "control_SST: 1000,1001,1002\n$")
        # DIRT runs of about 0.3 s and SST runs as long: the moments KillWhen.sh waits for last that long.
        set(quick --quick --iterations 20000 --world Greedy --quiet)
        set(logs greedy.dirt.log greedy.sst-rrt.log)

        if(MODE STREQUAL "resume")
            run_step(uninterrupted COMMAND "${BENCHMARK}" ${quick} --log whole.log)
            signal_when(KILL "killed.greedy.dirt.log.partial" "" 137 ${quick} --log killed.log)
            signal_when(KILL "killed.greedy.sst-rrt.log.partial" "" 137 ${quick} --log killed.log --resume)
            expect_match("${signalled_output}" "\n  resumed from killed\\.greedy\\.dirt\\.log\\.partial: [12] of 3 runs"
                         "the first resumed run")
            signal_when(KILL KillWhen.out "resumed from killed\\.greedy\\.sst-rrt\\.log\\.partial" 137 ${quick}
                        --log killed.log --resume)
            expect_match("${signalled_output}" "\n  resumed from killed\\.greedy\\.dirt\\.log: 3 of 3 runs finished\n"
                         "the second resumed run")
            run_step(resumed COMMAND "${BENCHMARK}" ${quick} --log killed.log --resume)
            expect_match("${step_output}" "\n  resumed from killed\\.greedy\\.sst-rrt\\.log\\.partial: [1-5] of 6 runs"
                         "the last resumed run")
            expect_match("${step_output}" "logs: killed\\.greedy\\.dirt\\.log killed\\.greedy\\.sst-rrt\\.log\n"
                         "the last resumed run")
            expect_no_files("*.partial")
            expect_no_files("*.tmp")

            run_step(statistics_whole COMMAND "${STATISTICS}" -d whole.db whole.greedy.dirt.log
                     whole.greedy.sst-rrt.log)
            run_step(statistics_killed COMMAND "${STATISTICS}" -d killed.db killed.greedy.dirt.log
                     killed.greedy.sst-rrt.log)
            run_step(seeds COMMAND "${SQLITE3}" killed.db "${seeds_per_planner}")
            expect_match("${step_output}" "${all_seeds}" "every run once in the resumed logs")
            dirt_rows(whole.db whole_rows)
            dirt_rows(killed.db killed_rows)
            if(NOT whole_rows STREQUAL killed_rows OR whole_rows STREQUAL "")
                message(FATAL_ERROR "DIRT's resumed runs differ from the uninterrupted ones:\n${whole_rows}---\n"
                                    "${killed_rows}")
            endif()
        else()
            signal_when(INT "int.greedy.dirt.log.partial" "" 130 ${quick} --log int.log)
            string(CONCAT interrupted "^ompl_dirt_benchmark: interrupted in run [12] of DIRT-Random on Greedy; its "
                                      "finished runs are in int\\.greedy\\.dirt\\.log\\.partial\\. Run the same "
                                      "command with --resume to finish the benchmark\\.\n$")
            expect_match("${signalled_error}" "${interrupted}" "the interruption message")
            expect_no_files("int.greedy.dirt.log")
            expect_no_files("*.tmp")
            run_step(statistics_partial COMMAND "${STATISTICS}" -d partial.db int.greedy.dirt.log.partial)
            run_step(partial_runs COMMAND "${SQLITE3}" partial.db "SELECT group_concat(run_seed) FROM runs")
            expect_match("${step_output}" "^1000(,1001)?\n$" "the runs of the partial log")

            # Other flags than the partial log's: refused before anything runs or prints, naming the difference.
            foreach(case "--runs;2;3 runs per planner, this command's 2"
                         "--seed;2;'base seed INTEGER' is 1, this command's 2")
                list(GET case 0 flag)
                list(GET case 1 value)
                list(GET case 2 difference)
                execute_process(COMMAND "${BENCHMARK}" ${quick} --log int.log --resume ${flag} ${value}
                                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                                ERROR_VARIABLE err)
                string(CONCAT mismatch "^ompl_dirt_benchmark: error: --resume: int\\.greedy\\.dirt\\.log\\.partial is "
                                       "of another command \\(${difference}\\): resume with the flags that wrote it, "
                                       "or run without --resume\n$")
                if(NOT code EQUAL 2 OR NOT out STREQUAL "" OR NOT err MATCHES "${mismatch}")
                    message(FATAL_ERROR "--resume ${flag} ${value}: exit code ${code}\n${out}---\n${err}")
                endif()
            endforeach()

            signal_when(TERM "int.greedy.sst-rrt.log.partial" "" 130 ${quick} --log int.log --resume)
            expect_match("${signalled_error}"
                         "interrupted in run [0-9] of (SST|RRT) on Greedy; its finished runs are in int\\.greedy\\."
                         "the interruption message")
            expect_match("${signalled_error}" "in int\\.greedy\\.sst-rrt\\.log\\.partial\\." "the partial log")
            run_step(resumed COMMAND "${BENCHMARK}" ${quick} --log int.log --resume)
            expect_no_files("*.partial")
            run_step(statistics COMMAND "${STATISTICS}" -d int.db int.greedy.dirt.log int.greedy.sst-rrt.log)
            run_step(seeds COMMAND "${SQLITE3}" int.db "${seeds_per_planner}")
            expect_match("${step_output}" "${all_seeds}" "every run once after SIGINT, SIGTERM and --resume")
        endif()
    else()
        message(FATAL_ERROR "BenchmarkTests.cmake: unknown MODE '${MODE}'")
    endif()
    return()
endif()

# ---- Declaring the tests ---------------------------------------------------------------------------------------

if(NOT TARGET ompl_dirt_benchmark)
    return()
endif()
find_program(OMPL_DIRT_BENCHMARK_STATISTICS ompl_benchmark_statistics HINTS /usr/bin
             DOC "OMPL's log-to-SQLite tool (Debian package ompl-demos)")
find_program(OMPL_DIRT_SQLITE3 sqlite3 DOC "SQLite's command-line shell, to inspect benchmark databases")
set(ompl_dirt_benchmark_script ${CMAKE_CURRENT_LIST_FILE})
# The report's plots: scripts/benchmark_frame.py with Debian's python3 (python3-matplotlib), which the top-level
# CMakeLists.txt chooses.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(ompl_dirt_plots -DPYTHON=${Python3_EXECUTABLE} -DFRAME=${PROJECT_SOURCE_DIR}/scripts/benchmark_frame.py)

if(OMPL_DIRT_BENCHMARK_STATISTICS)
    add_test(NAME benchmark_quick_pipeline
             COMMAND ${CMAKE_COMMAND} -DMODE=pipeline -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                     -DREPORT=${OMPL_DIRT_REPORT} -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS}
                     -DSQLITE3=${OMPL_DIRT_SQLITE3} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/pipeline
                     ${ompl_dirt_plots} -P ${ompl_dirt_benchmark_script})
    set_tests_properties(benchmark_quick_pipeline PROPERTIES LABELS benchmark TIMEOUT 120)
else()
    message(STATUS "ompl_benchmark_statistics not found (Debian package ompl-demos): benchmark_quick_pipeline skipped")
endif()

# Killed, interrupted and resumed benchmarks: KillWhen.sh (bash) signals them at chosen moments.
find_program(OMPL_DIRT_BASH bash DOC "bash, to run tests/cli/KillWhen.sh")
if(OMPL_DIRT_BENCHMARK_STATISTICS AND OMPL_DIRT_SQLITE3 AND OMPL_DIRT_BASH)
    foreach(mode resume interrupt)
        add_test(NAME benchmark_${mode}
                 COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                         -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS} -DSQLITE3=${OMPL_DIRT_SQLITE3}
                         -DBASH=${OMPL_DIRT_BASH} -DKILL_WHEN=${CMAKE_CURRENT_LIST_DIR}/KillWhen.sh
                         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/${mode} -P ${ompl_dirt_benchmark_script})
        set_tests_properties(benchmark_${mode} PROPERTIES LABELS benchmark TIMEOUT 120)
    endforeach()
else()
    message(STATUS "ompl_benchmark_statistics, sqlite3 or bash not found: benchmark_resume, benchmark_interrupt "
                   "skipped")
endif()

add_test(NAME benchmark_parameters
         COMMAND ${CMAKE_COMMAND} -DMODE=parameters -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                 -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS} -DSQLITE3=${OMPL_DIRT_SQLITE3}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/parameters -P ${ompl_dirt_benchmark_script})
set_tests_properties(benchmark_parameters PROPERTIES LABELS benchmark TIMEOUT 60)

add_test(NAME benchmark_config
         COMMAND ${CMAKE_COMMAND} -DMODE=config -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                 -DCONFIGS=${PROJECT_SOURCE_DIR}/benchmarks/configs -DSTATISTICS=${OMPL_DIRT_BENCHMARK_STATISTICS}
                 -DSQLITE3=${OMPL_DIRT_SQLITE3} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/config
                 -P ${ompl_dirt_benchmark_script})
set_tests_properties(benchmark_config PROPERTIES LABELS benchmark TIMEOUT 120)

add_test(NAME benchmark_time_budget
         COMMAND ${CMAKE_COMMAND} -DMODE=time_budget -DBENCHMARK=$<TARGET_FILE:ompl_dirt_benchmark>
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/time_budget -P ${ompl_dirt_benchmark_script})
set_tests_properties(benchmark_time_budget PROPERTIES LABELS benchmark TIMEOUT 60)

# ompl_dirt_benchmark_usage_test(<name> <tool target> <stderr regex> ARGS <arg>...): ompl_dirt_usage_test() of label
# benchmark.
function(ompl_dirt_benchmark_usage_test name target error)
    cmake_parse_arguments(PARSE_ARGV 3 test "" "" "ARGS")
    ompl_dirt_usage_test(benchmark_${name} ${target} "${error}" LABEL benchmark ARGS ${test_ARGS})
endfunction()

ompl_dirt_benchmark_usage_test(zero_runs ompl_dirt_benchmark "--runs: '0'" ARGS --runs 0)
ompl_dirt_benchmark_usage_test(resume_nothing ompl_dirt_benchmark
                               "--resume: nothing to resume, no log of this command and no partial log \\(none\\.greedy\\.dirt\\.log\\.partial, \\.\\.\\.\\) exists"
                               ARGS --quick --world Greedy --log none.log --resume)
ompl_dirt_benchmark_usage_test(unknown_planner ompl_dirt_benchmark "'prm'" ARGS --planners dirt,prm)
ompl_dirt_benchmark_usage_test(unknown_sampler ompl_dirt_benchmark "--sampler: unknown sampler 'foo'"
                               ARGS --sampler foo)
ompl_dirt_benchmark_usage_test(unknown_world ompl_dirt_benchmark "no_such\\.world" ARGS --world no_such.world)
ompl_dirt_benchmark_usage_test(no_budget_without_dirt ompl_dirt_benchmark "--budget" ARGS --planners sst)
ompl_dirt_benchmark_usage_test(time_budget_and_iterations ompl_dirt_benchmark
                               "--time-budget .* cannot be combined with --iterations"
                               ARGS --time-budget 1 --iterations 100)
ompl_dirt_benchmark_usage_test(time_budget_not_positive ompl_dirt_benchmark "--time-budget: '0'" ARGS --time-budget 0)
ompl_dirt_benchmark_usage_test(unknown_config ompl_dirt_benchmark "--dirt-config: unknown configuration 'fast'"
                               ARGS --dirt-config default,fast)
ompl_dirt_benchmark_usage_test(config_same_planner ompl_dirt_benchmark "make two DIRT configurations the same planner"
                               ARGS --dirt-config default,classic --param dirt.state_cost_selection=0
                                    --param dirt.informed_sampling=0 --param dirt.goal_truncation=0
                                    --param dirt.wavefront_heuristic=0 --param dirt.acceleration_heuristic=0)
# Malformed configuration files (tests/cli/data/configs): one line naming the file, the line and the key.
set(configs ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/configs)
ompl_dirt_benchmark_usage_test(config_unknown_key ompl_dirt_benchmark
                               "unknown_key\\.cfg:11: save_paths: unknown key in \\[benchmark\\] \\(known: time_limit"
                               ARGS --config ${configs}/unknown_key.cfg)
ompl_dirt_benchmark_usage_test(config_unknown_section ompl_dirt_benchmark
                               "unknown_section\\.cfg:9: \\[plots\\]: unknown section"
                               ARGS --config ${configs}/unknown_section.cfg)
ompl_dirt_benchmark_usage_test(config_bad_value ompl_dirt_benchmark
                               "bad_value\\.cfg:7: run_count: 'thirty' is not an integer from 1 to 1000"
                               ARGS --config ${configs}/bad_value.cfg)
ompl_dirt_benchmark_usage_test(config_bad_parameter ompl_dirt_benchmark
                               "bad_parameter\\.cfg:9: dirt\\.blossom_number: DIRT's blossom_number: '-3' is not an"
                               ARGS --config ${configs}/bad_parameter.cfg)
ompl_dirt_benchmark_usage_test(config_missing_section ompl_dirt_benchmark
                               "missing_section\\.cfg: no \\[planner\\] section"
                               ARGS --config ${configs}/missing_section.cfg)
ompl_dirt_benchmark_usage_test(config_duplicate_name ompl_dirt_benchmark
                               "duplicate_name\\.cfg:10: dirt: the planner name DIRT-Curated is taken by an earlier"
                               ARGS --config ${configs}/duplicate_name.cfg)
ompl_dirt_benchmark_usage_test(config_missing_file ompl_dirt_benchmark "--config: no configuration file 'none\\.cfg'"
                               ARGS --config none.cfg)
ompl_dirt_benchmark_usage_test(config_is_dirt_config ompl_dirt_benchmark
                               "DIRT's configurations are --dirt-config classic" ARGS --config classic)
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
                               "DIRT's max_iterations is set by the iterations option" ARGS --param dirt.max_iterations=10)
ompl_dirt_benchmark_usage_test(param_planner_not_run ompl_dirt_benchmark "is for rrt, but --planners runs dirt, sst"
                               ARGS --planners dirt,sst --param rrt.goal_bias=0.1)
ompl_dirt_benchmark_usage_test(shard_malformed ompl_dirt_benchmark "--shard: '2of4' is not K/N" ARGS --shard 2of4)
ompl_dirt_benchmark_usage_test(shard_zero ompl_dirt_benchmark "--shard: '0' is not an integer from 1 to 4"
                               ARGS --shard 0/4 --planners dirt)
ompl_dirt_benchmark_usage_test(shard_past_count ompl_dirt_benchmark "--shard: '5' is not an integer from 1 to 4"
                               ARGS --shard 5/4 --planners dirt)
ompl_dirt_benchmark_usage_test(shard_needs_budget ompl_dirt_benchmark
                               "--shard with SST or RRT needs --budget S or --time-budget S" ARGS --shard 1/2)
ompl_dirt_benchmark_usage_test(shard_more_than_cells ompl_dirt_benchmark
                               "--shard 1/7: 6 \\(world, run\\) cells cannot fill 7 shards"
                               ARGS --shard 1/7 --planners dirt --runs 3)
# The report (scripts/benchmark_report.py) with pytest: its Markdown on the shipped databases byte for byte, its
# usage errors and failures (tests/report/test_report.py).
add_test(NAME report_tests
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/run_pytest.py ${PROJECT_SOURCE_DIR}/scripts
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/tests/report)
set_tests_properties(report_tests PROPERTIES LABELS benchmark TIMEOUT 120 SKIP_RETURN_CODE 77)

# A database from a --quick run under load, whose best-cost plot has a y range of a rounding error: both plots must
# still be drawn.
add_test(NAME report_near_equal_costs
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/benchmark_frame.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/report_near_equal_costs.db
                 --plots ${CMAKE_CURRENT_BINARY_DIR}/report_near_equal_costs)
set_tests_properties(report_near_equal_costs PROPERTIES LABELS benchmark TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "greedy_best_cost\\.svg")
# The plots' errors: a file that is no database, a database without runs, a Python without matplotlib; and the plots of
# a database without a solved run.
add_test(NAME report_plots_errors
         COMMAND ${CMAKE_COMMAND} -DMODE=plot_errors -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/cli/data
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/plot_errors ${ompl_dirt_plots}
                 -P ${ompl_dirt_benchmark_script})
set_tests_properties(report_plots_errors PROPERTIES LABELS benchmark TIMEOUT 60)

# The report on shipped databases: one from before the run property "propagations" (the one above), and one
# with it for some runs (tests/cli/data/report_propagations.db: a --quick run of 3 runs per planner on Greedy, the
# column added with sqlite3, the long experiment texts cut).
foreach(case old propagations)
    if(case STREQUAL "old")
        set(database ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/report_near_equal_costs.db)
    else()
        set(database ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/report_propagations.db)
    endif()
    add_test(NAME report_data_${case}
             COMMAND ${CMAKE_COMMAND} -DMODE=report_data -DCASE=${case} -DDB=${database}
                     -DREPORT=${OMPL_DIRT_REPORT} -DSQLITE3=${OMPL_DIRT_SQLITE3}
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/benchmark/report_data_${case}
                     ${ompl_dirt_plots} -P ${ompl_dirt_benchmark_script})
    set_tests_properties(report_data_${case} PROPERTIES LABELS benchmark TIMEOUT 30)
endforeach()
