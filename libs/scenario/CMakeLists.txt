# pelorus::scenario: scenario files (Pelorus format + colav-simulator import),
# framework-independent.
pel_add_library(pelorus_scenario INSTALL INCLUDE include PRIVATE yaml-cpp fmt::fmt
  SOURCES src/geometry.cpp src/yaml_reader.cpp src/loader.cpp src/colav_simulator.cpp
          src/writer.cpp src/land_csv.cpp src/generator.cpp)
target_compile_features(pelorus_scenario PUBLIC cxx_std_20)

# Converts a scenario of either format to the Pelorus format (used to produce
# scenarios/imazu/*.yaml from the colav-simulator suite).
add_executable(pelorus_scenario_convert tools/convert.cpp)
target_link_libraries(pelorus_scenario_convert PRIVATE pelorus_scenario)
target_compile_options(pelorus_scenario_convert PRIVATE ${PELORUS_WARNINGS})

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(scenario_tests
    SOURCES test/loader_test.cpp test/colav_import_test.cpp test/scenario_files_test.cpp test/land_csv_test.cpp
            test/generator_test.cpp test/trondheim_test.cpp
    LIBS pelorus_scenario pelorus::marine)
endif()

# libFuzzer target (clang only, PELORUS_FUZZ; see scripts/fuzz.sh).
if(PELORUS_FUZZ)
  add_executable(scenario_fuzz fuzz/fuzz_scenario.cpp src/geometry.cpp src/yaml_reader.cpp
                               src/loader.cpp src/colav_simulator.cpp src/writer.cpp src/land_csv.cpp)
  target_include_directories(scenario_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(scenario_fuzz PRIVATE yaml-cpp fmt::fmt)
  target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
