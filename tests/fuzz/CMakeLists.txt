# The fuzz targets (docs/fuzzing.md): one source each, defining LLVMFuzzerTestOneInput.
#
#   ompl_dirt_fuzz_target(<name> <source> LIBRARIES <target>...)
#
# With OMPL_DIRT_FUZZ (cmake/Fuzzing.cmake) the target is the libFuzzer executable fuzz_<name>; in every other build
# it is the same source with ReplayMain.cpp, fuzz_<name>_replay. Either way the CTest test fuzz.<name> (label fuzz)
# runs it once on every input of corpus/<name>/ and regressions/<name>/, so the sanitizer build checks each input
# that ever found a bug.

function(ompl_dirt_fuzz_target name source)
    cmake_parse_arguments(PARSE_ARGV 2 fuzz "" "" "LIBRARIES")
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
        list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    if(OMPL_DIRT_FUZZ)
        set(target fuzz_${name})
        add_executable(${target} ${source})
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        set(replay_only -runs=0)  # libFuzzer runs the inputs of the directories once and stops
    else()
        set(target fuzz_${name}_replay)
        add_executable(${target} ${source} ReplayMain.cpp)
        set(replay_only "")
    endif()
    target_link_libraries(${target} PRIVATE ${fuzz_LIBRARIES})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    add_test(NAME fuzz.${name} COMMAND ${target} ${replay_only} ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

# The library's parsers.
ompl_dirt_fuzz_target(world WorldFuzzer.cpp LIBRARIES ompl_dirt)
ompl_dirt_fuzz_target(vehicle VehicleFileFuzzer.cpp LIBRARIES ompl_dirt)
ompl_dirt_fuzz_target(map MapFuzzer.cpp LIBRARIES ompl_dirt)
ompl_dirt_fuzz_target(model ModelFuzzer.cpp LIBRARIES ompl_dirt)
ompl_dirt_fuzz_target(dataset DatasetFuzzer.cpp LIBRARIES ompl_dirt)

# The tools' command lines, where the tool's folder is part of this build.
foreach(tool plan collect worlds benchmark conformance train longrun)
    if(TARGET ompl_dirt_${tool}_command_line)
        string(SUBSTRING ${tool} 0 1 initial)
        string(TOUPPER ${initial} initial)
        string(SUBSTRING ${tool} 1 -1 rest)
        ompl_dirt_fuzz_target(${tool}_flags ${initial}${rest}FlagsFuzzer.cpp LIBRARIES ompl_dirt_${tool}_command_line)
    endif()
endforeach()

# ompl_dirt_benchmark's configuration files.
if(TARGET ompl_dirt_benchmark_command_line)
    ompl_dirt_fuzz_target(benchmark_config BenchmarkConfigFuzzer.cpp LIBRARIES ompl_dirt_benchmark_command_line)
endif()
