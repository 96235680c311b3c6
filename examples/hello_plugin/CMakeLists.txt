# An out-of-tree Pelorus plugin: builds against the installed SDK and pelorus::marine only.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pelorus install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(hello_plugin CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Pelorus 0.1 CONFIG REQUIRED COMPONENTS marine)
pelorus_add_plugin(hello_plugin SOURCES hello_plugin.cpp LIBS pelorus::marine)
