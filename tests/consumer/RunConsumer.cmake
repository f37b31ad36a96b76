file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
    endif()
    message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# CMake: find_package(ompl_dirt).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
run(${WORK_DIR}/build/rigid_body_with_controls)

# pkg-config: the same program compiled by hand with `pkg-config --cflags --libs ompl_dirt`.
find_program(PKG_CONFIG pkg-config)
if(NOT PKG_CONFIG)
    message(FATAL_ERROR "pkg-config not found (scripts/install-deps.sh installs it)")
endif()
set(ENV{PKG_CONFIG_PATH} ${prefix}/${LIBDIR}/pkgconfig)
execute_process(COMMAND ${PKG_CONFIG} --modversion ompl_dirt OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config does not find ompl_dirt.pc in ${prefix}/${LIBDIR}/pkgconfig")
endif()
message(STATUS "pkg-config: ompl_dirt ${version}")
execute_process(COMMAND ${PKG_CONFIG} --cflags ompl_dirt OUTPUT_VARIABLE cflags OUTPUT_STRIP_TRAILING_WHITESPACE)
# A static library needs its private dependencies (FCL, Boost) on the link line too.
if(SHARED)
    set(static)
else()
    set(static --static)
endif()
execute_process(COMMAND ${PKG_CONFIG} --libs ${static} ompl_dirt OUTPUT_VARIABLE libs OUTPUT_STRIP_TRAILING_WHITESPACE)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
separate_arguments(libs UNIX_COMMAND "${libs}")
# -std=c++17 after the flags: OMPL's and FCL's .pc files add -std=c++14 and -std=c++11 (see cmake/ompl_dirt.pc.in).
run(${CXX} ${cflags} -std=c++17 ${SOURCE_DIR}/main.cpp -o ${WORK_DIR}/consumer_pkg_config ${libs})
# pkg-config gives no run path: the loader is told where the installed library is.
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/${LIBDIR} ${WORK_DIR}/consumer_pkg_config)

# An installed tool finds the installed library by its run path alone.
if(INSTALLED_TOOL)
    run(${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${prefix}/${BINDIR}/${INSTALLED_TOOL} --help)
endif()

# The installed report finds its scripts in the prefix's share/ompl_dirt/scripts.
if(EXISTS ${prefix}/${BINDIR}/ompl_dirt_report)
    run(${prefix}/${BINDIR}/ompl_dirt_report ${REPORT_DB})
endif()
