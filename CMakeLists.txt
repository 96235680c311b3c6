# Pelorus: plugin-based autonomy framework for surface vessels.
# The framework (host, C ABI, C++ SDK) knows nothing of radars or ships; everything
# domain-specific lives in libs/ (framework-independent libraries) and plugins/.
cmake_minimum_required(VERSION 3.25)
project(Pelorus VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(PELORUS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PELORUS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PELORUS_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(PELORUS_FUZZ "Build the libFuzzer targets (needs clang; scripts/fuzz.sh)" OFF)
# Build only some plugins (or libs), ';'-separated folder names, with what they need
# (framework/cmake/PelorusComponents.cmake); empty = everything. `ipda` or `plugins/ipda`
# names the plugin, `libs/nmea` the library of the same folder name.
set(PELORUS_COMPONENTS "" CACHE STRING "Only these plugins/libs and their dependencies (empty = all)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Real data recorded by others is bundled in data/ (each set with its licence and origin,
# data/README.md) so that a plain clone tests itself; $PELORUS_DATA_DIR at configure time or
# -DPELORUS_DATA_DIR=... points elsewhere (a newer copy of the same sets).
if(DEFINED ENV{PELORUS_DATA_DIR})
  set(_pel_data_default "$ENV{PELORUS_DATA_DIR}")
else()
  set(_pel_data_default "${CMAKE_SOURCE_DIR}/data")
endif()
set(PELORUS_DATA_DIR "${_pel_data_default}" CACHE PATH "Folder with the real recordings used by tests and tools")
if(NOT EXISTS "${PELORUS_DATA_DIR}/README.md")
  message(FATAL_ERROR "PELORUS_DATA_DIR=${PELORUS_DATA_DIR} holds no data sets (no README.md); "
                      "the bundled sets are in ${CMAKE_SOURCE_DIR}/data")
endif()
set(PELORUS_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")

if(PELORUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Our own code compiles without warnings; third-party headers come in as SYSTEM.
set(PELORUS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-missing-field-initializers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PCAP IMPORTED_TARGET libpcap)
find_package(ZLIB REQUIRED)
# MCAP chunk compression (zstd, lz4) and JSON for the Foxglove views: Debian's libraries.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(nlohmann_json 3.10 REQUIRED)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/framework/cmake")
include(PelorusTesting)

if(PELORUS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(PELORUS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(framework)

# Framework-independent libraries first (plugins link them), then plugins.
include(PelorusComponents)
pel_resolve_components(_pel_dirs "${PELORUS_COMPONENTS}")
foreach(dir IN LISTS _pel_dirs)
  add_subdirectory(${dir})
endforeach()

# The framework's own tests load many plugins and the test plugins; a partial build skips them.
if(PELORUS_BUILD_TESTS AND NOT PELORUS_COMPONENTS)
  add_subdirectory(tests)
endif()
if(PELORUS_BUILD_BENCHMARKS AND NOT PELORUS_COMPONENTS AND EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
