# Tests of ompl_dirt_collect (label: cli). This file has two roles:
# - included by tests/CMakeLists.txt, it declares the tests;
# - run as `cmake -DMODE=... -DTOOL=<exe> -DWORK_DIR=<dir> -P CollectTests.cmake`, it is the test itself:
#     MODE=collect: a tiny collection writes one complete shard per world and nothing else; a rerun skips them;
#       a shard deleted and collected again is byte-identical (seeded); --max-samples stops after whole worlds;
#       a shard made with other map settings is refused;
#     MODE=merge: shards merged from the directory and from a file list give the same file with every sample;
#     MODE=dagger: a data-aggregation round (--learner MODEL, the shipped FC model) writes its shards, says which
#       learner planned, is seeded like a curated run, and records other states than the curated run of the world;
#     MODE=kill: a collection killed with SIGKILL three times (while world 0, 2 and 4 are planned or just after;
#       KillWhen.sh waits for their files), and run again each time, ends with the same files, byte for byte, as an
#       uninterrupted one: no .partial file is left and every shard is complete;
# Each test works in its own directory under the build tree, emptied first. Collections are kept tiny
# (150 DIRT iterations, 100 candidates per set): each run takes well under a second. MODE=kill plans 2000
# iterations per world, about 0.2 s, so that a kill can land while a world is planned.

if(CMAKE_SCRIPT_MODE_FILE)
    set(tiny --iterations 150 --candidates 100)

    # run_tool(<name> EXIT <code> ARGS <arg>...): sets tool_output, tool_error and tool_report.
    function(run_tool name)
        cmake_parse_arguments(PARSE_ARGV 1 run "" "EXIT" "ARGS")
        execute_process(COMMAND "${TOOL}" ${run_ARGS} WORKING_DIRECTORY "${WORK_DIR}"
                        RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
        set(report "${name}: ${TOOL} ${run_ARGS}\nexit code: ${code}\n--- stdout\n${out}--- stderr\n${err}---")
        if(NOT code STREQUAL "${run_EXIT}")
            message(FATAL_ERROR "${name}: expected exit code ${run_EXIT}\n${report}")
        endif()
        set(tool_output "${out}" PARENT_SCOPE)
        set(tool_error "${err}" PARENT_SCOPE)
        set(tool_report "${report}" PARENT_SCOPE)
    endfunction()

    function(expect_match text regex what)
        if(NOT text MATCHES "${regex}")
            message(FATAL_ERROR "${what}: no match for '${regex}' in\n${text}")
        endif()
    endfunction()

    # The directory holds exactly the files named (sorted), e.g. no *.partial left behind.
    function(expect_files dir)
        file(GLOB present RELATIVE "${dir}" "${dir}/*")
        list(SORT present)
        set(expected ${ARGN})
        list(SORT expected)
        if(NOT present STREQUAL expected)
            message(FATAL_ERROR "${dir} holds '${present}', expected '${expected}'")
        endif()
    endfunction()

    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")

    if(MODE STREQUAL "collect")
        # 1. Two worlds: two shards, nothing else; stderr is not a terminal, so one progress line per world.
        run_tool(collect EXIT 0 ARGS --out data --worlds 0:2 --seed 4 ${tiny})
        expect_files("${WORK_DIR}/data" shard_4_0.ods shard_4_1.ods)
        expect_match("${tool_output}" "2 collected, 0 present already, 0 skipped" "summary")
        expect_match("${tool_output}" "samples: +[1-9][0-9]* collected" "summary")
        expect_match("${tool_error}" "^world 0 \\(shard_4_0\\.ods\\): [0-9]+ samples[^\n]*1/2 worlds[^\n]*ETA[^\n]*\n"
                     "progress lines")
        expect_match("${tool_error}" "\nworld 1 \\(shard_4_1\\.ods\\): [0-9]+ samples[^\n]*2/2 worlds[^\n]*\n$"
                     "progress lines")
        file(SHA256 "${WORK_DIR}/data/shard_4_1.ods" first_hash)
        file(TIMESTAMP "${WORK_DIR}/data/shard_4_0.ods" first_time "%s")

        # 2. The rerun skips both shards and writes nothing.
        run_tool(rerun EXIT 0 ARGS --out data --worlds 0:2 --seed 4 ${tiny} --quiet)
        expect_match("${tool_output}" "0 collected, 2 present already" "rerun summary")
        if(NOT tool_error STREQUAL "")
            message(FATAL_ERROR "--quiet printed progress\n${tool_report}")
        endif()
        file(TIMESTAMP "${WORK_DIR}/data/shard_4_0.ods" rerun_time "%s")
        if(NOT rerun_time STREQUAL first_time)
            message(FATAL_ERROR "the rerun rewrote shard_4_0.ods\n${tool_report}")
        endif()

        # 3. Resuming after a lost shard recollects exactly that world, byte for byte.
        file(REMOVE "${WORK_DIR}/data/shard_4_1.ods")
        run_tool(resume EXIT 0 ARGS --out data --worlds 0:2 --seed 4 ${tiny} --quiet)
        expect_match("${tool_output}" "1 collected, 1 present already" "resume summary")
        file(SHA256 "${WORK_DIR}/data/shard_4_1.ods" second_hash)
        if(NOT first_hash STREQUAL second_hash)
            message(FATAL_ERROR "world 1 collected twice with the same seed gave different shards\n${tool_report}")
        endif()

        # 4. --max-samples 1: the first world reaches it, so the run stops after it, with that world complete.
        run_tool(max_samples EXIT 0 ARGS --out limited --worlds 0:5 --seed 4 ${tiny} --max-samples 1 --quiet)
        expect_files("${WORK_DIR}/limited" shard_4_0.ods)
        expect_match("${tool_output}" "stopped: +--max-samples 1 reached after world 0" "max-samples summary")
        file(SHA256 "${WORK_DIR}/limited/shard_4_0.ods" limited_hash)
        file(SHA256 "${WORK_DIR}/data/shard_4_0.ods" full_hash)
        if(NOT limited_hash STREQUAL full_hash)
            message(FATAL_ERROR "--max-samples truncated a shard\n${tool_report}")
        endif()

        # 5. The same directory with other map settings: refused, not mixed.
        run_tool(other_settings EXIT 2 ARGS --out data --worlds 0:2 --seed 4 ${tiny} --map-size 8 --quiet)
        expect_match("${tool_error}" "^ompl_dirt_collect: error: [^\n]*shard_4_0\\.ods: a shard made with other settings[^\n]*\n$"
                     "other settings")
    elseif(MODE STREQUAL "merge")
        run_tool(collect EXIT 0 ARGS --out data --worlds 3:6 --seed 2 ${tiny} --world-frame --map-size 8 --quiet)
        expect_files("${WORK_DIR}/data" shard_2_3.ods shard_2_4.ods shard_2_5.ods)
        string(REGEX MATCH "samples: +([0-9]+) collected" collected "${tool_output}")
        set(samples "${CMAKE_MATCH_1}")

        # From the directory (the output inside it is not an input), then from a file list: identical files.
        run_tool(merge_dir EXIT 0 ARGS --merge data/all.ods data)
        expect_match("${tool_output}" "merged: +3 files, ${samples} samples into data/all\\.ods" "merge summary")
        run_tool(merge_dir_again EXIT 0 ARGS --merge data/all.ods data)
        expect_match("${tool_output}" "merged: +3 files, ${samples} samples" "merge with the output in the directory")
        run_tool(merge_files EXIT 0
                 ARGS --merge listed.ods data/shard_2_3.ods data/shard_2_4.ods data/shard_2_5.ods)
        file(SHA256 "${WORK_DIR}/data/all.ods" dir_hash)
        file(SHA256 "${WORK_DIR}/listed.ods" list_hash)
        if(NOT dir_hash STREQUAL list_hash)
            message(FATAL_ERROR "merging the directory and the listed files differ\n${tool_report}")
        endif()
        # One 88-byte header; the samples of all shards.
        set(shard_bytes 0)
        foreach(world 3 4 5)
            file(SIZE "${WORK_DIR}/data/shard_2_${world}.ods" size)
            math(EXPR shard_bytes "${shard_bytes} + ${size} - 88")
        endforeach()
        file(SIZE "${WORK_DIR}/listed.ods" merged_size)
        math(EXPR expected_size "${shard_bytes} + 88")
        if(NOT merged_size EQUAL expected_size)
            message(FATAL_ERROR "merged file has ${merged_size} bytes, the shards' samples ${expected_size}")
        endif()
        expect_files("${WORK_DIR}" data listed.ods)

        # A merged file merges again (the header counts are right), and shards of other settings do not mix.
        run_tool(collect_other EXIT 0 ARGS --out other --worlds 0:1 --seed 2 ${tiny} --map-size 8 --quiet)
        run_tool(merge_mixed EXIT 2 ARGS --merge mixed.ods listed.ods other/shard_2_0.ods)
        expect_match("${tool_error}" "^ompl_dirt_collect: error: other/shard_2_0\\.ods: header disagrees[^\n]*map frame world vs robot\n$"
                     "mixed merge")
        if(EXISTS "${WORK_DIR}/mixed.ods" OR EXISTS "${WORK_DIR}/mixed.ods.partial")
            message(FATAL_ERROR "a failed merge left a file\n${tool_report}")
        endif()
        # A window centred ahead and another heuristic cap are recorded: such shards do not mix with the others.
        run_tool(collect_ahead EXIT 0 ARGS --out ahead --worlds 3:4 --seed 2 ${tiny} --world-frame --map-size 8
                 --map-offset 0.5 --heuristic-cap 60 --quiet)
        run_tool(merge_ahead EXIT 2 ARGS --merge ahead.ods data/shard_2_3.ods ahead/shard_2_3.ods)
        expect_match("${tool_error}" "^ompl_dirt_collect: error: ahead/shard_2_3\\.ods: header disagrees[^\n]*map forward offset 0 vs 0\\.5\n$"
                     "merge across window offsets")
    elseif(MODE STREQUAL "dagger")
        run_tool(curated EXIT 0 ARGS --out curated --worlds 0:2 --seed 4 ${tiny} --quiet)
        run_tool(dagger EXIT 0 ARGS --out round1 --worlds 0:2 --seed 4 ${tiny} --learner "${MODEL}" --quiet)
        expect_files("${WORK_DIR}/round1" shard_4_0.ods shard_4_1.ods)
        expect_match("${tool_output}" "planner: +DIRT with the All learned sampler of [^\n]*fc\\.model \\(DAgger round"
                     "dagger summary")
        expect_match("${tool_output}" "samples: +[1-9][0-9]* collected" "dagger summary")
        run_tool(dagger_again EXIT 0 ARGS --out again --worlds 0:2 --seed 4 ${tiny} --learner "${MODEL}" --quiet)
        foreach(world 0 1)
            file(SHA256 "${WORK_DIR}/round1/shard_4_${world}.ods" first)
            file(SHA256 "${WORK_DIR}/again/shard_4_${world}.ods" second)
            file(SHA256 "${WORK_DIR}/curated/shard_4_${world}.ods" curated)
            if(NOT first STREQUAL second)
                message(FATAL_ERROR "a DAgger round run twice with the same seed gave different shards")
            endif()
            if(first STREQUAL curated)
                message(FATAL_ERROR "the DAgger round recorded the curated run's data")
            endif()
        endforeach()
        # The rounds merge with the curated data (same header): the union a DAgger iteration trains on.
        run_tool(union EXIT 0 ARGS --merge union.ods curated round1)
        expect_match("${tool_output}" "merged: +4 files" "union of the rounds")
        run_tool(exploit EXIT 0 ARGS --out exploit --worlds 0:1 --seed 4 ${tiny} --learner "${MODEL}"
                 --learner-mode exploit)
        expect_match("${tool_output}" "DIRT with the Exploit learned sampler" "exploit summary")
    elseif(MODE STREQUAL "kill")
        set(settings --worlds 0:6 --seed 4 --iterations 2000 --candidates 100 --quiet)
        set(collection --out data ${settings})
        run_tool(uninterrupted EXIT 0 ARGS --out reference ${settings})
        # Each moment: a glob that KillWhen.sh waits for. A world's partial file exists while it is planned, its
        # shard from the end of its planning (so a busy machine that polls too late still kills a moment later).
        foreach(moment "data/shard_4_0.ods*" "data/shard_4_2.ods" "data/shard_4_4.ods*")
            execute_process(COMMAND "${BASH}" "${KILL_WHEN}" KILL "${moment}" "" -- "${TOOL}" ${collection}
                            WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                            ERROR_VARIABLE err)
            if(NOT code EQUAL 0 OR NOT out STREQUAL "signalled: exit code 137\n")
                message(FATAL_ERROR "no SIGKILL when ${moment} appeared: exit code ${code}\n${out}${err}")
            endif()
        endforeach()
        run_tool(resumed EXIT 0 ARGS ${collection})
        expect_match("${tool_output}" "[1-5] collected, [1-5] present already" "the resumed run's summary")
        file(GLOB shards RELATIVE "${WORK_DIR}/reference" "${WORK_DIR}/reference/*")
        expect_files("${WORK_DIR}/data" ${shards})
        foreach(shard ${shards})
            file(SHA256 "${WORK_DIR}/reference/${shard}" expected)
            file(SHA256 "${WORK_DIR}/data/${shard}" resumed)
            if(NOT expected STREQUAL resumed)
                message(FATAL_ERROR "${shard} after three kills differs from the uninterrupted run's")
            endif()
        endforeach()
    else()
        message(FATAL_ERROR "CollectTests.cmake: unknown MODE '${MODE}'")
    endif()
    return()
endif()

# ---- Declaring the tests ---------------------------------------------------------------------------------------

if(NOT TARGET ompl_dirt_collect)
    return()
endif()
set(ompl_dirt_collect_script ${CMAKE_CURRENT_LIST_FILE})

find_program(OMPL_DIRT_BASH bash DOC "bash, to run tests/cli/KillWhen.sh")
set(modes collect merge dagger)
if(OMPL_DIRT_BASH)
    list(APPEND modes kill)
endif()
foreach(mode ${modes})
    add_test(NAME cli_collect_${mode}
             COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DTOOL=$<TARGET_FILE:ompl_dirt_collect>
                     -DBASH=${OMPL_DIRT_BASH} -DKILL_WHEN=${CMAKE_CURRENT_LIST_DIR}/KillWhen.sh
                     -DMODEL=${PROJECT_SOURCE_DIR}/models/fc.model
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/collect_${mode} -P ${ompl_dirt_collect_script})
    set_tests_properties(cli_collect_${mode} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# ompl_dirt_collect_usage_test(<name> <stderr regex> [SETUP text_file] ARGS <arg>...): ompl_dirt_usage_test() with
# the input file text.ods.
function(ompl_dirt_collect_usage_test name error)
    cmake_parse_arguments(PARSE_ARGV 2 test "" "SETUP" "ARGS")
    ompl_dirt_usage_test(cli_collect_${name} ompl_dirt_collect "${error}" SETUP "${test_SETUP}" DEFINE FILE=text.ods
                         ARGS ${test_ARGS})
endfunction()

ompl_dirt_collect_usage_test(no_arguments "--out DIR is required" ARGS)
# --vehicle as in ompl_dirt_plan: the problem of every world; a vehicle file that does not load is a usage error.
ompl_dirt_collect_usage_test(vehicle_impossible "--vehicle: .*negative_track.yaml: track_width: '-0.6' is not above 0"
                             ARGS --out data --worlds 0:1
                                  --vehicle ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/vehicles/negative_track.yaml)
ompl_dirt_collect_usage_test(vehicle_missing "--vehicle: no_such.yaml: no such vehicle file"
                             ARGS --out data --worlds 0:1 --vehicle no_such.yaml)
ompl_dirt_collect_usage_test(merge_vehicle "--merge takes input files, not --vehicle"
                             ARGS --merge out.ods in.ods --vehicle ${PROJECT_SOURCE_DIR}/vehicles/paper.yaml)
ompl_dirt_tool_run_test(cli_collect_vehicle ompl_dirt_collect LABEL cli OUTPUT "worlds: +0:1 seed 1: 1 collected"
                        ARGS --out data --worlds 0:1 --iterations 150 --candidates 100 --quiet
                             --vehicle ${PROJECT_SOURCE_DIR}/vehicles/paper.yaml)
ompl_dirt_collect_usage_test(no_worlds "--worlds A:B is required" ARGS --out data)
ompl_dirt_collect_usage_test(empty_range "--worlds: empty range '5:5'" ARGS --out data --worlds 5:5)
ompl_dirt_collect_usage_test(reversed_range "--worlds: empty range '7:2'" ARGS --out data --worlds 7:2)
ompl_dirt_collect_usage_test(bad_range "--worlds: '0-4' is not a range" ARGS --out data --worlds 0-4)
ompl_dirt_collect_usage_test(negative_world "--worlds: '-1' is not an integer" ARGS --out data --worlds -1:3)
ompl_dirt_collect_usage_test(zero_iterations "--iterations: '0'" ARGS --out data --worlds 0:1 --iterations 0)
ompl_dirt_collect_usage_test(bad_candidates "--candidates: 'many'" ARGS --out data --worlds 0:1 --candidates many)
ompl_dirt_collect_usage_test(big_map "--map-size: '300' is not an integer from 1 to 256"
                             ARGS --out data --worlds 0:1 --map-size 300)
ompl_dirt_collect_usage_test(bad_resolution "--map-resolution: '-0.5'" ARGS --out data --worlds 0:1 --map-resolution -0.5)
ompl_dirt_collect_usage_test(far_map_offset "--map-offset: '2\\.5' is not a number from 0 to 2"
                             ARGS --out data --worlds 0:1 --map-offset 2.5)
ompl_dirt_collect_usage_test(negative_map_offset "--map-offset: '-1' is not a number from 0 to 2"
                             ARGS --out data --worlds 0:1 --map-offset -1)
ompl_dirt_collect_usage_test(zero_heuristic_cap "--heuristic-cap: '0' is not a number > 0"
                             ARGS --out data --worlds 0:1 --heuristic-cap 0)
ompl_dirt_collect_usage_test(merge_with_offset "--merge takes input files, not --map-offset"
                             ARGS --merge out.ods in.ods --map-offset 1)
ompl_dirt_collect_usage_test(learner_mode_alone "--learner-mode goes with --learner MODEL"
                             ARGS --out data --worlds 0:1 --learner-mode all)
ompl_dirt_collect_usage_test(bad_learner_mode "--learner-mode: 'both' is not all or exploit"
                             ARGS --out data --worlds 0:1 --learner text.ods --learner-mode both)
ompl_dirt_collect_usage_test(learner_missing "missing\\.model" ARGS --out data --worlds 0:1 --learner missing.model)
ompl_dirt_collect_usage_test(learner_not_a_model "text\\.ods" SETUP text_file
                             ARGS --out data --worlds 0:1 --learner text.ods)
ompl_dirt_collect_usage_test(merge_with_learner "--merge takes input files, not --learner"
                             ARGS --merge out.ods in.ods --learner m.model)
ompl_dirt_collect_usage_test(zero_max_samples "--max-samples: '0'" ARGS --out data --worlds 0:1 --max-samples 0)
ompl_dirt_collect_usage_test(unknown_flag "no-such-flag" ARGS --out data --worlds 0:1 --no-such-flag)
ompl_dirt_collect_usage_test(out_is_a_file "--out: 'text\\.ods' exists and is not a directory" SETUP text_file
                             ARGS --out text.ods --worlds 0:1)
ompl_dirt_collect_usage_test(stray_argument "unexpected argument 'extra\\.ods'" ARGS --out data --worlds 0:1 extra.ods)
ompl_dirt_collect_usage_test(shard_malformed "--shard: '1-4' is not K/N" ARGS --out data --worlds 0:8 --shard 1-4)
ompl_dirt_collect_usage_test(shard_past_count "--shard: '5' is not an integer from 1 to 4"
                             ARGS --out data --worlds 0:8 --shard 5/4)
ompl_dirt_collect_usage_test(shard_more_than_worlds "--shard 1/9: the 8 worlds of --worlds cannot fill 9 shards"
                             ARGS --out data --worlds 0:8 --shard 1/9)
ompl_dirt_collect_usage_test(shard_and_max_samples "--shard cannot be combined with --max-samples"
                             ARGS --out data --worlds 0:8 --shard 1/2 --max-samples 10)
ompl_dirt_collect_usage_test(merge_with_shard "--merge takes input files, not --shard"
                             ARGS --merge out.ods --shard 1/2 in.ods)
ompl_dirt_collect_usage_test(merge_no_inputs "--merge: no input files" ARGS --merge out.ods)
ompl_dirt_collect_usage_test(merge_with_worlds "--merge takes input files, not --worlds"
                             ARGS --merge out.ods --worlds 0:1 in.ods)
ompl_dirt_collect_usage_test(merge_missing_input "missing\\.ods: no such data file" ARGS --merge out.ods missing.ods)
ompl_dirt_collect_usage_test(merge_foreign_input "text\\.ods: not an ompl_dirt data file" SETUP text_file
                             ARGS --merge out.ods text.ods)
ompl_dirt_collect_usage_test(merge_no_output_dir "--merge: directory 'no_such_dir' does not exist" SETUP text_file
                             ARGS --merge no_such_dir/out.ods text.ods)
ompl_dirt_collect_usage_test(merge_empty_dir "a directory without \\.ods data files" ARGS --merge out.ods .)
