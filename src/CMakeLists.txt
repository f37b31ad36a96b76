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
if(OMPL_DIRT_BUILD_SHARED)
    add_library(ompl_dirt SHARED ${library_sources} ${embedded_sources})
else()
    add_library(ompl_dirt STATIC ${library_sources} ${embedded_sources})
endif()
add_library(ompl_dirt::ompl_dirt ALIAS ompl_dirt)
target_include_directories(ompl_dirt PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_dirt PUBLIC ompl_dirt_ompl Eigen3::Eigen PRIVATE fcl yaml-cpp PNG::PNG)
target_compile_features(ompl_dirt PUBLIC cxx_std_17)
target_compile_options(ompl_dirt PRIVATE -Wall -Wextra -Wpedantic)
# The ABI may change with every minor version before 1.0 (the package config accepts the same minor version only),
# so the SOVERSION is MAJOR.MINOR there and MAJOR from 1.0 on.
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(ompl_dirt_soversion ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
    set(ompl_dirt_soversion ${PROJECT_VERSION_MAJOR})
endif()
# The run path of the installed tools (CMAKE_INSTALL_RPATH) is theirs: the library finds its dependencies as usual.
set_target_properties(ompl_dirt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${ompl_dirt_soversion} INSTALL_RPATH "")

# Shipped models: found in the source tree when built from it, else where `cmake --install` puts them.
# OMPL_DIRT_SOURCE_DATA=OFF (the pip build, setup.py) looks only where they are installed.
option(OMPL_DIRT_SOURCE_DATA "Find the shipped models and vehicles in the source tree first" ON)
set(source_models "")
set(source_vehicles "")
if(OMPL_DIRT_SOURCE_DATA)
    set(source_models "${PROJECT_SOURCE_DIR}/models")
    set(source_vehicles "${PROJECT_SOURCE_DIR}/vehicles")
endif()
target_compile_definitions(ompl_dirt PRIVATE OMPL_DIRT_SOURCE_MODEL_DIR="${source_models}"
                                             OMPL_DIRT_INSTALLED_MODEL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_dirt/models"
                                             OMPL_DIRT_SOURCE_VEHICLE_DIR="${source_vehicles}"
                                             OMPL_DIRT_INSTALLED_VEHICLE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ompl_dirt/vehicles")
