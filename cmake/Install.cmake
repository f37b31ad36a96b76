include(CMakePackageConfigHelpers)

install(DIRECTORY include/ompl_dirt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ompl_dirt ompl_dirt_ompl EXPORT ompl_dirtTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/worlds)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ompl_dirt/models)
install(EXPORT ompl_dirtTargets NAMESPACE ompl_dirt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)

configure_package_config_file(cmake/ompl_dirtConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_dirtConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_dirt)
