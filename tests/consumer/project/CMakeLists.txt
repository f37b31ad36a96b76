# A downstream project: finds the installed ompl_dirt package and plans once.
cmake_minimum_required(VERSION 3.16)
project(ompl_dirt_consumer LANGUAGES CXX)
find_package(ompl_dirt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_dirt::ompl_dirt)

# OMPL's RigidBodyPlanningWithControls demo with DIRT as its planner.
add_executable(rigid_body_with_controls rigid_body_with_controls.cpp)
target_link_libraries(rigid_body_with_controls PRIVATE ompl_dirt::ompl_dirt)
