# -DOMPL_DIRT_FUZZ=ON: the libFuzzer build (docs/fuzzing.md). Everything is compiled with AddressSanitizer and
# UndefinedBehaviorSanitizer (a UB report aborts) and with libFuzzer's coverage instrumentation; the fuzz targets of
# tests/fuzz/ are then executables fuzz_<target> linked with -fsanitize=fuzzer. libFuzzer comes with clang only.

option(OMPL_DIRT_FUZZ "Build the libFuzzer fuzz targets fuzz_<target> (clang only; implies ASan and UBSan)" OFF)
if(NOT OMPL_DIRT_FUZZ)
    return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMPL_DIRT_FUZZ needs clang and libFuzzer, not ${CMAKE_CXX_COMPILER_ID}: configure a new build "
                        "directory with CC=clang CXX=clang++ (Debian 12: apt-get install clang libclang-rt-14-dev)")
endif()
if(OMPL_DIRT_SANITIZE OR OMPL_DIRT_TSAN)
    message(FATAL_ERROR "OMPL_DIRT_FUZZ brings its own sanitizers: leave OMPL_DIRT_SANITIZE and OMPL_DIRT_TSAN off")
endif()
add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
