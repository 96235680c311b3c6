# pelorus::tracking — the models shared by the radar trackers (NCV motion, polar measurement
# noise converted to NED, chi^2 gate). Header only; depends on Eigen.
pel_add_library(pelorus_tracking INTERFACE INSTALL INCLUDE include PUBLIC Eigen3::Eigen)
target_compile_features(pelorus_tracking INTERFACE cxx_std_20)
