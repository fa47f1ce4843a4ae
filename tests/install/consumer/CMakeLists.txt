# A robot's own program using an installed midas: find_package, link the planner, plan SAM.
cmake_minimum_required(VERSION 3.25)
project(midas_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(midas REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE midas::planner)
