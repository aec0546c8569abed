# A user's own project that builds a machine model on the installed rotordrop
# plugin: find_package(rotordrop) and link rotordrop::rotordrop.
cmake_minimum_required(VERSION 3.22)
project(rotordrop_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rotordrop REQUIRED)
add_executable(amb_touchdown amb_touchdown.cpp)
target_link_libraries(amb_touchdown PRIVATE rotordrop::rotordrop)
