# Helpers shared by every folder of the tree: plugin targets and GoogleTest suites.
include_guard(GLOBAL)
include(GoogleTest OPTIONAL)

# pel_add_plugin(<name> SOURCES ... [MANIFEST file] [LIBS ...])
# MANIFEST is the generated <name>.plugin.yaml (scripts/manifests.sh), checked by a test;
# by default the <name>.plugin.yaml beside the calling CMakeLists.txt, when there is one.
# Builds plugins/<name> as a MODULE library "pelorus_<name>.so" into build/plugins,
# with hidden visibility so only pel_plugin_entry is exported. OUTPUT_DIR puts
# test-only plugins elsewhere so users never see them.
function(pel_add_plugin name)
  cmake_parse_arguments(P "" "MANIFEST;OUTPUT_DIR" "SOURCES;LIBS" ${ARGN})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR "${PELORUS_PLUGIN_OUTPUT_DIR}")
  endif()
  if(NOT P_MANIFEST AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.plugin.yaml")
    set(P_MANIFEST "${CMAKE_CURRENT_SOURCE_DIR}/${name}.plugin.yaml")
  endif()
  set(target pelorus_${name})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE pelorus::sdk ${P_LIBS})
  target_compile_options(${target} PRIVATE ${PELORUS_WARNINGS})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIR}")
  if(NOT PELORUS_SANITIZE)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  if(P_MANIFEST)
    # The manifest is generated from the descriptors (scripts/manifests.sh) and checked
    # by a test, so the copy beside the .so always says what the library does.
    configure_file(${P_MANIFEST} "${P_OUTPUT_DIR}/${target}.plugin.yaml" COPYONLY)
    if(PELORUS_BUILD_TESTS)
      get_filename_component(mf "${P_MANIFEST}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
      add_test(NAME manifest.${name}
               COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:pelorus> -DLIB=$<TARGET_FILE:${target}>
                       -DFILE=${mf}
                       -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${target}.plugin.yaml.generated
                       -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/CheckManifest.cmake)
    endif()
  endif()
  add_dependencies(pelorus_all_plugins ${target})
  if(P_OUTPUT_DIR STREQUAL PELORUS_PLUGIN_OUTPUT_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION lib/pelorus/plugins)
  endif()
endfunction()

# pel_add_gtest(<name> SOURCES ... [LIBS ...])
# Every test gets the paths it may need as compile definitions (and the host
# binary as $PELORUS_BIN), so tests never hard-code the build layout. The host
# finds the in-tree plugins next to itself (<exe>/../plugins).
function(pel_add_gtest name)
  if(NOT PELORUS_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${T_LIBS})
  target_compile_options(${name} PRIVATE ${PELORUS_WARNINGS})
  # tests/support: helpers shared by tests (process.hpp: run the host, scratch folders, files).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    PELORUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PELORUS_DATA_DIR="${PELORUS_DATA_DIR}"
    PELORUS_BINARY_DIR="${CMAKE_BINARY_DIR}"
    PELORUS_PLUGIN_DIR="${PELORUS_PLUGIN_OUTPUT_DIR}")
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PELORUS_BIN=$<TARGET_FILE:pelorus>")
  add_dependencies(${name} pelorus pelorus_all_plugins)
endfunction()

# pel_add_library(<target> [INTERFACE] [INSTALL] [SOURCES ...] [INCLUDE <dir>] [PUBLIC ...] [PRIVATE ...])
# A library of the tree (static; INTERFACE for header-only) built with our warnings. INCLUDE is its
# public include folder, in the build tree and, installed, <prefix>/include. INSTALL puts it and
# the headers below INCLUDE into the exported package as pelorus::<target without "pelorus_">
# (also the in-tree alias), so that out-of-tree plugins link the models the in-tree ones use.
function(pel_add_library target)
  cmake_parse_arguments(L "INTERFACE;INSTALL" "INCLUDE" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  string(REGEX REPLACE "^pelorus_" "" _short ${target})
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    set(_scope INTERFACE)
  else()
    add_library(${target} STATIC ${L_SOURCES})
    target_compile_options(${target} PRIVATE ${PELORUS_WARNINGS})
    set(_scope PUBLIC)
  endif()
  if(L_INCLUDE)
    get_filename_component(_inc "${L_INCLUDE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    target_include_directories(${target} ${_scope}
      $<BUILD_INTERFACE:${_inc}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  endif()
  target_link_libraries(${target} ${_scope} ${L_PUBLIC})
  if(L_PRIVATE)
    target_link_libraries(${target} PRIVATE ${L_PRIVATE})
  endif()
  if(L_INSTALL)
    add_library(pelorus::${_short} ALIAS ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${_short})
    if(PELORUS_SANITIZE AND NOT L_INTERFACE)
      # An installed static library built with the sanitizers calls their runtimes, so
      # whatever links it (an out-of-tree plugin too) must link them as well.
      target_link_options(${target} INTERFACE -fsanitize=address,undefined)
    endif()
    install(TARGETS ${target} EXPORT PelorusTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    if(L_INCLUDE)
      install(DIRECTORY ${_inc}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    endif()
  endif()
endfunction()
