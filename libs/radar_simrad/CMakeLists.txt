# libs/radar_simrad: Simrad/Navico radar (BR24/3G/4G/HALO) code that needs no host, shared by the
# radar_simrad plugin, the trackers' tests and tools (plugins/ipda) and the benchmarks:
#   pelorus::navico          protocol codec, no I/O
#   pelorus::navico_capture  pcap/pcapng(.gz) reader, IPv4 reassembly, stream classification, radar-info
#   pelorus::radar_plots     plot extraction (CFAR, clustering, NED conversion), guard/exclusion zones
#   pelorus::radar_sim       spoke-level simulator and plot-level radar model
set(_rs ${CMAKE_CURRENT_SOURCE_DIR})
pel_add_library(pelorus_navico INSTALL INCLUDE include SOURCES src/navico.cpp src/halo.cpp)
target_compile_features(pelorus_navico PUBLIC cxx_std_20)
pel_add_library(pelorus_navico_capture INSTALL PUBLIC pelorus_navico ZLIB::ZLIB
  PRIVATE nlohmann_json::nlohmann_json
  SOURCES src/capture.cpp src/stream.cpp src/radar_info.cpp)
pel_add_library(pelorus_radar_plots INSTALL PUBLIC pelorus_navico PRIVATE yaml-cpp
  SOURCES src/plot_extractor.cpp src/geometry.cpp src/zones.cpp)
pel_add_library(pelorus_radar_sim INSTALL PUBLIC pelorus_radar_plots pelorus_navico SOURCES src/radar_sim.cpp)

add_executable(radar_info_tool tools/radar_info_main.cpp)
target_link_libraries(radar_info_tool PRIVATE pelorus_navico_capture)

pel_add_gtest(radar_protocol_test SOURCES test/protocol_test.cpp LIBS pelorus_navico)
pel_add_gtest(radar_capture_test SOURCES test/capture_test.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_golden_test SOURCES test/golden_test.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_roundtrip_test SOURCES test/roundtrip_test.cpp LIBS pelorus_radar_sim pelorus_navico_capture)
pel_add_gtest(radar_fastpath_test SOURCES test/fastpath_test.cpp LIBS pelorus_radar_sim pelorus_radar_plots pelorus_navico)
pel_add_gtest(radar_halo_test SOURCES test/halo_test.cpp LIBS pelorus_radar_sim pelorus_navico_capture)

# ---- fuzzing (clang + libFuzzer; PELORUS_FUZZ, off by default; see fuzz/run.sh) ---------------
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
