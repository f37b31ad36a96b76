cmake_minimum_required(VERSION 3.16)
project(ompl_dirt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Debian's interpreter, which has the packages of scripts/install-deps.sh (numpy, matplotlib, pytest) and for which
# pybind11-dev is made, over any other python3 that comes first on PATH: the one every find_package(Python3) here uses.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OMPL_DIRT_BUILD_SHARED "Build libompl_dirt as a shared library (OFF: static)" ON)
option(OMPL_DIRT_BUILD_TESTS "Build the test suite" ON)
option(OMPL_DIRT_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OMPL_DIRT_BUILD_DEMOS "Build the command-line tools" ON)
option(OMPL_DIRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMPL_DIRT_TSAN "Build with ThreadSanitizer (excludes OMPL_DIRT_SANITIZE)" OFF)
option(OMPL_DIRT_PYTHON "Build the Python module ompl_dirt when pybind11 is found" ON)
option(OMPL_DIRT_PYTHON_REQUIRED "Fail the configuration when the Python module cannot be built" OFF)

# The libtorch training tool (learning/); the planning library never links torch.
find_package(Torch QUIET)
if(Torch_FOUND)
    option(OMPL_DIRT_BUILD_TRAINING "Build the libtorch training tool ompl_dirt_train" ON)
else()
    option(OMPL_DIRT_BUILD_TRAINING "Build the libtorch training tool ompl_dirt_train" OFF)
    message(STATUS "libtorch not found (apt-get install libtorch-dev libopenblas0): not building ompl_dirt_train")
endif()

if(OMPL_DIRT_SANITIZE AND OMPL_DIRT_TSAN)
    message(FATAL_ERROR "OMPL_DIRT_SANITIZE and OMPL_DIRT_TSAN exclude each other")
endif()
if(OMPL_DIRT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(OMPL_DIRT_TSAN)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
endif()

include(cmake/Fuzzing.cmake)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Tools.cmake)

# Installed tools find the installed shared library next to them (bin/../lib), wherever the prefix is.
file(RELATIVE_PATH bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${bin_to_lib}")

add_subdirectory(src)
if(OMPL_DIRT_BUILD_DEMOS OR OMPL_DIRT_BUILD_BENCHMARKS OR OMPL_DIRT_BUILD_TRAINING)
    add_subdirectory(tools/common)
endif()
if(OMPL_DIRT_BUILD_DEMOS)
    add_subdirectory(demos)
endif()
if(OMPL_DIRT_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(OMPL_DIRT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
# learning/ holds the training tool (OMPL_DIRT_BUILD_TRAINING) and its command line, which its fuzz target links.
if(TARGET ompl_dirt_cli AND (OMPL_DIRT_BUILD_TRAINING OR OMPL_DIRT_BUILD_TESTS OR OMPL_DIRT_FUZZ))
    add_subdirectory(learning)
endif()
# The Python module plans through the library's plan session, as ompl_dirt_plan does.
if(OMPL_DIRT_PYTHON)
    add_subdirectory(python)
endif()
if(OMPL_DIRT_BUILD_TESTS OR OMPL_DIRT_FUZZ)
    # After the tools' folders: the flag fuzzers link the tools' command-line libraries.
    add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake)
