# Installs this build into a scratch prefix and builds tests/consumer/project against it, with CMake's
# find_package and with pkg-config; runs the installed ompl_dirt_plan, which must find the installed library, and the
# installed ompl_dirt_report (Python) on a shipped database.
if(OMPL_DIRT_BUILD_DEMOS)
    set(installed_tool ompl_dirt_plan)
endif()
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DBUILD_TYPE=$<CONFIG> -DCXX=${CMAKE_CXX_COMPILER}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR} -DINSTALLED_TOOL=${installed_tool}
                 -DSHARED=${OMPL_DIRT_BUILD_SHARED} -DREPORT_DB=${CMAKE_CURRENT_SOURCE_DIR}/cli/data/report_propagations.db
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunConsumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS install TIMEOUT 900)
