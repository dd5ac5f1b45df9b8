# A project outside Petrel that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.22)
project(petrel_consumer LANGUAGES CXX)
find_package(petrel REQUIRED)
add_executable(petrel_consumer main.cpp)
target_link_libraries(petrel_consumer PRIVATE petrel::cortex petrel::cortex_analysis petrel::comms
                                              petrel::wisdom)
