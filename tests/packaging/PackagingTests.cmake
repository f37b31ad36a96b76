# The version is written once, in project(VERSION): package.xml must repeat it (label packaging).
add_test(NAME package_xml_version
         COMMAND ${CMAKE_COMMAND} -DPACKAGE_XML=${PROJECT_SOURCE_DIR}/package.xml -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_LIST_DIR}/CheckPackageXml.cmake)
set_tests_properties(package_xml_version PROPERTIES LABELS packaging)
