# pelorus::marine — 3-DOF vessel model, autopilot, LOS guidance, own-ship predictor.
# Framework independent: depends only on yaml-cpp (parameter files).
add_library(pelorus_marine STATIC
  src/vessel_params.cpp
  src/vessel_model.cpp
  src/autopilot.cpp
  src/los_guidance.cpp
  src/predictor.cpp)
add_library(pelorus::marine ALIAS pelorus_marine)
target_include_directories(pelorus_marine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pelorus_marine PRIVATE yaml-cpp)
target_compile_options(pelorus_marine PRIVATE ${PELORUS_WARNINGS})
target_compile_features(pelorus_marine PUBLIC cxx_std_20)

