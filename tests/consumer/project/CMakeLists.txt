# A downstream project: finds the installed ompl_dirt package and plans once.
cmake_minimum_required(VERSION 3.16)
project(ompl_dirt_consumer LANGUAGES CXX)
find_package(ompl_dirt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_dirt::ompl_dirt)
