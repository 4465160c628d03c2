# A separate project that uses an installed campath the way any other project would:
#   cmake -S tests/package/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX
# C++17 on purpose: campath states C++20 as a public requirement, which must reach this target.
cmake_minimum_required(VERSION 3.22)
project(campath_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_BUILD_TYPE Debug)  # the parent build type must not leak from or into a consumer
find_package(campath 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE campath::campath)
