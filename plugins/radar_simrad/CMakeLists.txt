# radar_simrad: Navico (Simrad BR24/3G/4G) radar driver, pcap replay, spoke-level simulator,
# plot extraction and a fast plot-level radar model.
#
# Framework-independent static libraries first (usable and tested without the host):
#   pelorus_navico         protocol codec, no I/O
#   pelorus_navico_capture pcap/pcapng(.gz) reader, IPv4 reassembly, stream classification, radar-info
#   pelorus_radar_plots    plot extraction (CFAR, clustering, NED conversion)
#   pelorus_radar_sim      spoke-level simulator and plot-level radar model
set(_rs ${CMAKE_CURRENT_SOURCE_DIR})

add_library(pelorus_navico STATIC src/navico.cpp src/halo.cpp)
target_include_directories(pelorus_navico PUBLIC ${_rs}/include)
target_compile_options(pelorus_navico PRIVATE ${PELORUS_WARNINGS})

add_library(pelorus_navico_capture STATIC src/capture.cpp src/stream.cpp src/radar_info.cpp)
target_link_libraries(pelorus_navico_capture PUBLIC pelorus_navico ZLIB::ZLIB)
target_compile_options(pelorus_navico_capture PRIVATE ${PELORUS_WARNINGS})

if(EXISTS ${_rs}/src/plot_extractor.cpp)
  add_library(pelorus_radar_plots STATIC src/plot_extractor.cpp src/geometry.cpp src/zones.cpp)
  target_link_libraries(pelorus_radar_plots PUBLIC pelorus_navico PRIVATE yaml-cpp)
  target_compile_options(pelorus_radar_plots PRIVATE ${PELORUS_WARNINGS})
endif()

add_executable(radar_info_tool tools/radar_info_main.cpp)
target_link_libraries(radar_info_tool PRIVATE pelorus_navico_capture)

add_library(pelorus_radar_sim STATIC src/radar_sim.cpp)
target_link_libraries(pelorus_radar_sim PUBLIC pelorus_radar_plots pelorus_navico)
target_compile_options(pelorus_radar_sim PRIVATE ${PELORUS_WARNINGS})

pel_add_gtest(radar_protocol_test SOURCES test/protocol_test.cpp LIBS pelorus_navico)
pel_add_gtest(radar_capture_test SOURCES test/capture_test.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_golden_test SOURCES test/golden_test.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_roundtrip_test SOURCES test/roundtrip_test.cpp LIBS pelorus_radar_sim pelorus_navico_capture)
pel_add_gtest(radar_fastpath_test SOURCES test/fastpath_test.cpp LIBS pelorus_radar_sim pelorus_radar_plots pelorus_navico)
pel_add_gtest(radar_halo_test SOURCES test/halo_test.cpp LIBS pelorus_radar_sim pelorus_navico_capture)
pel_add_gtest(radar_halo_e2e_test SOURCES test/halo_e2e_test.cpp)
if(TARGET radar_halo_e2e_test)
  target_include_directories(radar_halo_e2e_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()

# ---- the plugin module ------------------------------------------------------------------
pel_add_plugin(radar_simrad
  SOURCES src/plugin/plugin.cpp src/plugin/common.cpp src/plugin/driver_node.cpp
          src/plugin/replay_node.cpp src/plugin/simulator_node.cpp src/plugin/extractor_node.cpp
          src/plugin/plot_sim_node.cpp
  MANIFEST radar_simrad.plugin.yaml
  LIBS pelorus_radar_sim pelorus_navico_capture yaml-cpp)
if(TARGET pelorus_scenario)
  target_link_libraries(pelorus_radar_simrad PRIVATE pelorus_scenario)
  target_compile_definitions(pelorus_radar_simrad PRIVATE PELORUS_RADAR_HAVE_SCENARIO)
endif()


# ---- fuzzing (clang + libFuzzer; off by default; see fuzz/run.sh) ----------------------------
option(PELORUS_FUZZ "Build the radar_simrad libFuzzer targets (needs clang)" OFF)
if(PELORUS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PELORUS_FUZZ needs clang (libFuzzer); use fuzz/run.sh")
  endif()
  set(_fz_src src/navico.cpp src/halo.cpp src/capture.cpp src/stream.cpp)
  foreach(t datagram capture halo)
    add_executable(radar_fuzz_${t} fuzz/fuzz_${t}.cpp ${_fz_src})
    target_include_directories(radar_fuzz_${t} PRIVATE ${_rs}/include)
    target_compile_options(radar_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined -g)
    target_link_options(radar_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(radar_fuzz_${t} PRIVATE ZLIB::ZLIB)
  endforeach()
  add_executable(radar_fuzz_seed fuzz/seed_corpus.cpp)
  target_link_libraries(radar_fuzz_seed PRIVATE pelorus_navico_capture)
  file(GLOB _fz_caps ${PELORUS_DATA_DIR}/radar_pi/*.pcap.gz ${PELORUS_DATA_DIR}/navico-halo-pcap/*.pcap)
  set(_fz_out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_custom_command(OUTPUT ${_fz_out}/.stamp
    COMMAND radar_fuzz_seed ${_fz_out}/datagram ${_fz_out}/capture ${_fz_caps}
    COMMAND ${CMAKE_COMMAND} -E touch ${_fz_out}/.stamp
    DEPENDS radar_fuzz_seed ${_fz_caps}
    COMMENT "Seeding the radar fuzz corpora from the real captures")
  add_custom_target(radar_fuzz_corpus ALL DEPENDS ${_fz_out}/.stamp)
endif()

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_radar_simrad bench/bench_radar_simrad.cpp)
  target_link_libraries(bench_radar_simrad PRIVATE pelorus_radar_sim benchmark::benchmark)
  target_compile_options(bench_radar_simrad PRIVATE ${PELORUS_WARNINGS})
  add_executable(bench_spoke_path bench/bench_spoke_path.cpp)
  target_link_libraries(bench_spoke_path PRIVATE pelorus_radar_sim benchmark::benchmark)
  target_compile_options(bench_spoke_path PRIVATE ${PELORUS_WARNINGS})
endif()

pel_add_gtest(radar_plugin_test SOURCES test/plugin_test.cpp LIBS pelorus_navico pelorus::abi ${CMAKE_DL_LIBS})
if(TARGET radar_plugin_test)
  target_compile_definitions(radar_plugin_test PRIVATE RADAR_SIMRAD_DIR="${_rs}")
endif()
