# Default worlds are embedded from the shipped files, so there is one source of truth.
set(embedded_sources)
foreach(world greedy explore)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${world}_world.cpp)
    add_custom_command(OUTPUT ${out}
        COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/worlds/${world}.world -DOUTPUT=${out}
                -DSYMBOL=${world}World -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
        DEPENDS ${PROJECT_SOURCE_DIR}/worlds/${world}.world ${PROJECT_SOURCE_DIR}/cmake/EmbedFile.cmake
        COMMENT "Embedding worlds/${world}.world")
    list(APPEND embedded_sources ${out})
endforeach()

file(GLOB_RECURSE library_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ompl_dirt ${library_sources} ${embedded_sources})
add_library(ompl_dirt::ompl_dirt ALIAS ompl_dirt)
target_include_directories(ompl_dirt PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_dirt PUBLIC ompl_dirt_ompl Eigen3::Eigen PRIVATE fcl)
target_compile_options(ompl_dirt PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(ompl_dirt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# Shipped models: found in the source tree when built from it, else where `cmake --install` puts them.
target_compile_definitions(ompl_dirt PRIVATE OMPL_DIRT_SOURCE_MODEL_DIR="${PROJECT_SOURCE_DIR}/models"
                                             OMPL_DIRT_INSTALLED_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_dirt/models")
