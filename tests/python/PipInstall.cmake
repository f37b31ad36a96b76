# cmake -DSOURCE_DIR=... -DWORK_DIR=... -DPYTHON=... -P PipInstall.cmake: `python3 -m pip install .` into a fresh
# virtual environment, as docs/python.md shows it, offline: the build backend (setuptools) from Debian's wheels in
# /usr/share/python-wheels, numpy from the system's site-packages. Then the installed module imports from the
# environment, not the build tree, and plans with a learned sampler, whose model it finds in the environment's share/
# (the pip build looks for its data nowhere else, OMPL_DIRT_SOURCE_DATA=OFF).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run what)
    execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
    endif()
    set(output "${out}" PARENT_SCOPE)
endfunction()
run("python3 -m venv" ${PYTHON} -m venv --system-site-packages ${WORK_DIR}/venv)
# pip builds in a copy of the tree's files it needs, in its own temporary build directory.
run("pip install ." ${CMAKE_COMMAND} -E env JOBS=2 PIP_NO_INDEX=1 PIP_FIND_LINKS=/usr/share/python-wheels
    PIP_DISABLE_PIP_VERSION_CHECK=1 ${WORK_DIR}/venv/bin/python -m pip install ${SOURCE_DIR})
set(code "import ompl_dirt, os, sys; assert ompl_dirt.__file__.startswith(sys.prefix), ompl_dirt.__file__; "
         "r = ompl_dirt.plan(ompl_dirt.load_world('Greedy'), sampler='fc-all', iterations=3000, seed=1); "
         "assert r.exact and r.planner == 'DIRT-FC-All', r; print(r)")
run("the installed module" ${CMAKE_COMMAND} -E env --unset=PYTHONPATH --unset=OMPL_DIRT_MODELS PYTHONDONTWRITEBYTECODE=1
    ${WORK_DIR}/venv/bin/python -c "${code}")
message(STATUS "${output}")
