# The framework: C ABI (pelorus::abi), header-only C++ SDK (pelorus::sdk), the
# host library (pelorus_host) and the headless `pelorus` binary.

add_library(pelorus_abi INTERFACE)
add_library(pelorus::abi ALIAS pelorus_abi)
target_include_directories(pelorus_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

add_library(pelorus_sdk INTERFACE)
add_library(pelorus::sdk ALIAS pelorus_sdk)
target_link_libraries(pelorus_sdk INTERFACE pelorus_abi)
target_compile_features(pelorus_sdk INTERFACE cxx_std_17)

# Every plugin target adds itself here so tests can depend on "all plugins".
add_custom_target(pelorus_all_plugins)

# The recording reader of the SDK (pelorus/sdk/recording.hpp): the host's MCAP reader and
# message serialisation in a small static library, so that plugins and tools read
# recordings with the very code that wrote them. Linked into plugins (position independent)
# with hidden symbols, so that a plugin's copy never binds to the host's or another's.
set(PELORUS_RECORDING_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/mcap.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/schema.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/recording_reader.cpp)
add_library(pelorus_recording STATIC ${PELORUS_RECORDING_SOURCES})
add_library(pelorus::recording ALIAS pelorus_recording)
target_include_directories(pelorus_recording PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pelorus_recording PUBLIC pelorus_sdk PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)
target_compile_options(pelorus_recording PRIVATE ${PELORUS_WARNINGS})
if(PELORUS_SANITIZE)  # see pel_add_library: consumers of the installed archive need the runtimes
  target_link_options(pelorus_recording INTERFACE -fsanitize=address,undefined)
endif()
set_target_properties(pelorus_recording PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON EXPORT_NAME recording)

file(GLOB PELORUS_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM PELORUS_HOST_SOURCES ${PELORUS_RECORDING_SOURCES})
add_library(pelorus_host STATIC ${PELORUS_HOST_SOURCES})
add_library(pelorus::host ALIAS pelorus_host)
target_include_directories(pelorus_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                               ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(pelorus_host PUBLIC BOOST_DLL_USE_STD_FS
  PELORUS_VERSION="${PROJECT_VERSION}")
target_link_libraries(pelorus_host PUBLIC pelorus_sdk pelorus_recording yaml-cpp spdlog::spdlog fmt::fmt Boost::boost
                                          ${CMAKE_DL_LIBS} Threads::Threads)
target_link_libraries(pelorus_host PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 nlohmann_json::nlohmann_json)
target_compile_options(pelorus_host PRIVATE ${PELORUS_WARNINGS})

add_executable(pelorus apps/pelorus/main.cpp)
target_link_libraries(pelorus PRIVATE pelorus_host)
target_compile_options(pelorus PRIVATE ${PELORUS_WARNINGS})
set_target_properties(pelorus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The binary finds in-tree plugins without any environment when run from the build tree.
target_compile_definitions(pelorus PRIVATE
  PELORUS_BUILD_PLUGIN_DIR="${PELORUS_PLUGIN_OUTPUT_DIR}"
  PELORUS_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/lib/pelorus/plugins")

# Installation: ABI + SDK headers, the binary, plugins and a CMake package so a
# third party can find_package(Pelorus) and build a plugin out of tree.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/pelorus/abi include/pelorus/sdk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pelorus)
set_target_properties(pelorus_abi PROPERTIES EXPORT_NAME abi)
set_target_properties(pelorus_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS pelorus_abi pelorus_sdk pelorus_recording EXPORT PelorusTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS pelorus RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT PelorusTargets NAMESPACE pelorus:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pelorus)
configure_package_config_file(cmake/PelorusConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/PelorusConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pelorus)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PelorusConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PelorusConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/PelorusConfigVersion.cmake
              cmake/PelorusPluginHelpers.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Pelorus)

# ---- fuzzing (clang + libFuzzer; off by default; see scripts/fuzz.sh) -------------------------
if(PELORUS_FUZZ)
  foreach(t graph mcap)
    add_executable(host_fuzz_${t} fuzz/fuzz_${t}.cpp ${PELORUS_HOST_SOURCES}
                   ${PELORUS_RECORDING_SOURCES})
    target_include_directories(host_fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_definitions(host_fuzz_${t} PRIVATE PELORUS_VERSION="${PROJECT_VERSION}"
                                                      BOOST_DLL_USE_STD_FS)
    target_compile_options(host_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined -g)
    target_link_options(host_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(host_fuzz_${t} PRIVATE pelorus_sdk yaml-cpp spdlog::spdlog fmt::fmt
                                                 Boost::boost ${CMAKE_DL_LIBS} Threads::Threads
                                                 PkgConfig::ZSTD PkgConfig::LZ4
                                                 nlohmann_json::nlohmann_json)
  endforeach()
endif()
