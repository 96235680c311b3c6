# plugins/dds: the transport that carries cross-process connections over DDS
# (eProsima Fast DDS). Skipped, with a message, when Fast DDS is not installed
# (Debian: libfastrtps-dev libfastcdr-dev), so that the rest still builds.
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
if(NOT fastrtps_FOUND OR NOT fastcdr_FOUND)
  message(STATUS "plugins/dds: Fast DDS not found (apt-get install libfastrtps-dev "
                 "libfastcdr-dev) - the DDS transport, its tests and bench_dds are skipped")
  return()
endif()
message(STATUS "plugins/dds: Fast DDS ${fastrtps_VERSION}")

# Name mapping has no Fast DDS dependency; the tests use it directly.
add_library(pelorus_dds_names STATIC src/names.cpp)
target_include_directories(pelorus_dds_names PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(pelorus_dds_names PRIVATE ${PELORUS_WARNINGS})
set_target_properties(pelorus_dds_names PROPERTIES POSITION_INDEPENDENT_CODE ON)

pel_add_plugin(dds
  SOURCES src/plugin.cpp src/dds_transport.cpp
  MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/dds.plugin.yaml
  LIBS pelorus_dds_names fastrtps fastcdr)

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(dds_tests
    SOURCES test/dds_test.cpp
    LIBS pelorus_dds_names pelorus::sdk Threads::Threads ${CMAKE_DL_LIBS})
  target_compile_definitions(dds_tests PRIVATE DDS_PLUGIN="$<TARGET_FILE:pelorus_dds>")
  add_dependencies(dds_tests pelorus_dds)
endif()

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_dds bench/bench_dds.cpp)
  target_link_libraries(bench_dds PRIVATE pelorus::sdk benchmark::benchmark Threads::Threads
    ${CMAKE_DL_LIBS})
  target_compile_options(bench_dds PRIVATE ${PELORUS_WARNINGS})
  target_compile_definitions(bench_dds PRIVATE DDS_PLUGIN="$<TARGET_FILE:pelorus_dds>")
  add_dependencies(bench_dds pelorus_dds)
endif()
