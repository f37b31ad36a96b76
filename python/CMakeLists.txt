# The Python module ompl_dirt (docs/python.md): pybind11 and numpy from Debian (pybind11-dev, python3-numpy).
# Built into build/python (PYTHONPATH=build/python python3 -c "import ompl_dirt"); `cmake --install` puts it into
# the interpreter's site-packages under the install prefix (OMPL_DIRT_PYTHON_INSTALL_DIR).
if(OMPL_DIRT_SANITIZE OR OMPL_DIRT_TSAN OR OMPL_DIRT_FUZZ)
    message(STATUS "Python module: not built in sanitizer or fuzzing builds (the interpreter is not instrumented)")
    return()
endif()
# Debian's interpreter (chosen by the top-level CMakeLists.txt), for which python3-numpy and pybind11-dev are made.
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    set(level STATUS)
    if(OMPL_DIRT_PYTHON_REQUIRED)
        set(level FATAL_ERROR)
    endif()
    message(${level} "Python module: pybind11 or the Python headers not found (apt-get install pybind11-dev "
                   "python3-dev python3-numpy): not building it")
    return()
endif()

pybind11_add_module(ompl_dirt_python OmplDirtModule.cpp PythonManeuverSampler.cpp)
target_link_libraries(ompl_dirt_python PRIVATE ompl_dirt)
target_compile_options(ompl_dirt_python PRIVATE -Wall -Wextra)
set(OMPL_DIRT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the Python module is built")
set_target_properties(ompl_dirt_python PROPERTIES OUTPUT_NAME ompl_dirt
                                                  LIBRARY_OUTPUT_DIRECTORY ${OMPL_DIRT_PYTHON_DIR})

# The interpreter's site-packages under the install prefix, relative to it: the entry of its sys.path there (Debian:
# lib/python3.11/dist-packages under /usr/local, lib/python3/dist-packages under /usr); else
# lib/python3.X/site-packages, which PYTHONPATH then has to name.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sys; p = sys.argv[1].rstrip('/') + '/'; c = [x for x in sys.path if x.startswith(p) and x.endswith('-packages')]; print(c[0][len(p):] if c else '')"
                        ${CMAKE_INSTALL_PREFIX}
                OUTPUT_VARIABLE site_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
if(site_packages STREQUAL "")
    set(site_packages lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(OMPL_DIRT_PYTHON_INSTALL_DIR ${site_packages} CACHE STRING
    "where cmake --install puts the Python module, relative to CMAKE_INSTALL_PREFIX")
if(IS_ABSOLUTE "${OMPL_DIRT_PYTHON_INSTALL_DIR}")
    message(FATAL_ERROR "OMPL_DIRT_PYTHON_INSTALL_DIR must be relative to the install prefix, not "
                        "${OMPL_DIRT_PYTHON_INSTALL_DIR}")
endif()
file(RELATIVE_PATH module_to_lib ${CMAKE_INSTALL_PREFIX}/${OMPL_DIRT_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(ompl_dirt_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS ompl_dirt_python LIBRARY DESTINATION ${OMPL_DIRT_PYTHON_INSTALL_DIR})

# The pytest suite (tests/python), run by ctest with the interpreter the module is built for.
if(OMPL_DIRT_BUILD_TESTS)
    add_test(NAME python_tests
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/run_pytest.py ${OMPL_DIRT_PYTHON_DIR}
                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
    set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The installed module: `cmake --install` into a scratch prefix, then imported from there (PYTHONPATH = the prefix's
# OMPL_DIRT_PYTHON_INSTALL_DIR), finding the installed libompl_dirt by its run path alone, and planning.
if(OMPL_DIRT_BUILD_TESTS)
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/installed)
    add_test(NAME python_installed_module
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${scratch}
                     -DMODULE_DIR=${OMPL_DIRT_PYTHON_INSTALL_DIR} -DPYTHON=${Python3_EXECUTABLE}
                     -P ${PROJECT_SOURCE_DIR}/tests/python/InstalledModule.cmake)
    set_tests_properties(python_installed_module PROPERTIES LABELS "install;python" TIMEOUT 300)
endif()

# `python3 -m pip install .` in a fresh virtual environment (pyproject.toml, setup.py): builds the library and the
# module again from scratch (a few minutes), so its own label.
if(OMPL_DIRT_BUILD_TESTS)
    add_test(NAME python_pip_install
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pip
                     -DPYTHON=${Python3_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/tests/python/PipInstall.cmake)
    set_tests_properties(python_pip_install PROPERTIES LABELS "python;pip" TIMEOUT 1500)
endif()
