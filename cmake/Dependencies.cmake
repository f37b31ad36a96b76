# Third-party packages, all from Debian 12 (scripts/install-deps.sh installs them).
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system program_options)
# Occupancy-grid maps (world/OccupancyMap.h) and vehicle files (problem/VehicleFile.h): YAML; PNG images (also the
# map drawn in SVG pictures).
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)

# OMPL's config sets variables only; wrap them in a target.
if(NOT TARGET ompl_dirt_ompl)
    add_library(ompl_dirt_ompl INTERFACE)
    target_include_directories(ompl_dirt_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(ompl_dirt_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem
                                                   Boost::system)
endif()
