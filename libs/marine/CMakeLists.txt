# pelorus::marine — 3-DOF vessel model, autopilot, LOS guidance, own-ship predictor.
# Framework independent: depends only on yaml-cpp (parameter files).
pel_add_library(pelorus_marine INSTALL INCLUDE include PRIVATE yaml-cpp
  SOURCES src/vessel_params.cpp src/vessel_model.cpp src/autopilot.cpp src/los_guidance.cpp
          src/predictor.cpp)
# -fno-semantic-interposition: with -fPIC, GCC may not inline our own global functions
# (they could be interposed in a shared object), which defeats the unity build below.
target_compile_options(pelorus_marine PRIVATE -fno-semantic-interposition $<$<NOT:$<CONFIG:Debug>>:-O3>)
target_compile_features(pelorus_marine PUBLIC cxx_std_20)
# One translation unit so the model, autopilot law and predictor inline into the
# prediction loop (SB-MPC runs it ~25k steps per decision); no LTO needed.
set_target_properties(pelorus_marine PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

pel_add_gtest(marine_tests
  SOURCES
    test/vessel_model_test.cpp
    test/vessel_params_test.cpp
    test/autopilot_test.cpp
    test/los_guidance_test.cpp
    test/predictor_test.cpp
  LIBS pelorus::marine)

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_marine bench/bench_marine.cpp)
  target_link_libraries(bench_marine PRIVATE pelorus::marine benchmark::benchmark)
  target_compile_options(bench_marine PRIVATE ${PELORUS_WARNINGS})
endif()
