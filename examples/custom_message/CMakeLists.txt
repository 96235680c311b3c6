# Two out-of-tree Pelorus plugins exchanging a message type of their own
# (sea_state.h). Builds against the installed SDK only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pelorus install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(custom_message CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Pelorus 0.1 CONFIG REQUIRED)
pelorus_add_plugin(wave_buoy SOURCES wave_buoy.cpp)
pelorus_add_plugin(wave_stats SOURCES wave_stats.cpp)
