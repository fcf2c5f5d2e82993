# A project of someone else's that uses an installed semloc: find_package and one target.
cmake_minimum_required(VERSION 3.25)
project(semloc_downstream LANGUAGES CXX)
find_package(semloc 0.1 CONFIG REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE semloc::semloc)
