# pelorus::tracking — the models shared by the radar trackers (NCV motion, polar measurement
# noise converted to NED, chi^2 gate). Header only; depends on Eigen.
add_library(pelorus_tracking INTERFACE)
add_library(pelorus::tracking ALIAS pelorus_tracking)
target_include_directories(pelorus_tracking INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pelorus_tracking INTERFACE Eigen3::Eigen)
target_compile_features(pelorus_tracking INTERFACE cxx_std_20)
pel_install_lib(pelorus_tracking HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/include/pelorus/tracking)
