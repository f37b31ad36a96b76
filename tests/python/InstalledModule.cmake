# cmake -DBUILD_DIR=... -DPREFIX=... -DMODULE_DIR=... -DPYTHON=... -P InstalledModule.cmake: installs the build into
# PREFIX and imports the installed module from PREFIX/MODULE_DIR with no
# LD_LIBRARY_PATH, so that it must find the installed library by its run path; then plans Greedy with it. It runs in
# PREFIX: python -c puts the working directory first on sys.path, and the test's own is the build's module folder.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc})")
endif()
set(site ${PREFIX}/${MODULE_DIR})
file(GLOB module ${site}/ompl_dirt*.so)
if(NOT module)
    message(FATAL_ERROR "no ompl_dirt module installed in ${site}")
endif()
set(code "import ompl_dirt, os; assert os.path.dirname(ompl_dirt.__file__) == '${site}', ompl_dirt.__file__; r = ompl_dirt.plan(ompl_dirt.load_world('Greedy'), iterations=5000, seed=1); assert r.exact, r; print(r)")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1
                        ${PYTHON} -c "${code}"
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed module does not import and plan (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
