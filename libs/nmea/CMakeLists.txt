# pelorus_nmea0183 (the plugin module owns the name pelorus_nmea): NMEA 0183 framing/parsing/encoding and AIS decoding.
# Framework-independent: links nothing of Pelorus.
pel_add_library(pelorus_nmea0183 INSTALL INCLUDE include
  PUBLIC nlohmann_json::nlohmann_json
  SOURCES src/sentence.cpp src/nav.cpp src/ais.cpp src/stream.cpp)
target_compile_features(pelorus_nmea0183 PUBLIC cxx_std_20)

if(PELORUS_BUILD_TESTS)
  # Plain executables + add_test rather than pel_add_gtest: these tests need
  # neither the host nor any plugin, so they should not wait for them to build.
  foreach(t nmea_sentence_test nmea_ais_golden_test nmea_nav_test nmea_fuzz_replay_test)
    add_executable(${t} test/${t}.cpp)
    target_link_libraries(${t} PRIVATE pelorus_nmea0183 GTest::gtest GTest::gtest_main)
    target_compile_options(${t} PRIVATE ${PELORUS_WARNINGS})
    target_compile_definitions(${t} PRIVATE
      PELORUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      PELORUS_DATA_DIR="${PELORUS_DATA_DIR}"
      PELORUS_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${t} TEST_PREFIX "nmea_" DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
  endforeach()
  target_sources(nmea_fuzz_replay_test PRIVATE fuzz/nmea_fuzz_target.cpp)
  target_include_directories(nmea_fuzz_replay_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
endif()

# libFuzzer target (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DPELORUS_NMEA_FUZZ=ON
option(PELORUS_NMEA_FUZZ "Build the libFuzzer target nmea_fuzz (needs clang)" OFF)
if(PELORUS_NMEA_FUZZ OR PELORUS_FUZZ)
  add_executable(nmea_fuzz fuzz/nmea_fuzz_target.cpp fuzz/libfuzzer_main.cpp)
  target_link_libraries(nmea_fuzz PRIVATE pelorus_nmea0183)
  target_compile_options(nmea_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(nmea_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_nmea bench/bench_nmea.cpp)
  target_link_libraries(bench_nmea PRIVATE pelorus_nmea0183 benchmark::benchmark)
  target_compile_definitions(bench_nmea PRIVATE PELORUS_DATA_DIR="${PELORUS_DATA_DIR}")
endif()
