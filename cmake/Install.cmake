include(CMakePackageConfigHelpers)

install(DIRECTORY include/ompl_dirt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ompl_dirt ompl_dirt_ompl EXPORT ompl_dirtTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/worlds)
install(DIRECTORY maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/maps)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/models)
install(DIRECTORY vehicles/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/vehicles)
install(EXPORT ompl_dirtTargets NAMESPACE ompl_dirt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)

configure_package_config_file(cmake/ompl_dirtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)

# pkg-config: ompl_dirt.pc in LIBDIR/pkgconfig, its paths relative to itself (`cmake --install --prefix` works).
# FCL is private (no installed header includes it): Requires.private, so only `pkg-config --static` links it.
file(RELATIVE_PATH pc_to_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
file(RELATIVE_PATH pc_libdir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH pc_includedir ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_INCLUDEDIR})
string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
configure_file(cmake/ompl_dirt.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirt.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirt.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# colcon and ROS tools read the package manifest; its version must be the one above (test package_xml_version).
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt)
