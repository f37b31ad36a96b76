# Installs this build into a scratch prefix and builds tests/consumer/project against it.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DBUILD_TYPE=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/RunConsumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES LABELS install TIMEOUT 600)
