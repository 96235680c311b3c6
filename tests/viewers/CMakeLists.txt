# Recordings and Foxglove views checked by other projects' readers, run by node with the
# npm packages vendored in tests/npm (unpacked into the build tree; no registry at test time).
set(PELORUS_NPM_DIR ${CMAKE_BINARY_DIR}/npm)
file(GLOB _npm_tarballs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/npm/*.tgz)
add_custom_command(
  OUTPUT ${PELORUS_NPM_DIR}/unpacked.stamp
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/tests/npm -DDEST=${PELORUS_NPM_DIR}
          -P ${PROJECT_SOURCE_DIR}/tests/npm/unpack.cmake
  DEPENDS ${_npm_tarballs} ${PROJECT_SOURCE_DIR}/tests/npm/packages.txt
          ${PROJECT_SOURCE_DIR}/tests/npm/unpack.cmake
  COMMENT "Unpacking the vendored npm packages")
add_custom_target(pelorus_npm_packages DEPENDS ${PELORUS_NPM_DIR}/unpacked.stamp)

pel_add_gtest(viewers_test SOURCES viewers_test.cpp LIBS pelorus_host nlohmann_json::nlohmann_json)
if(TARGET viewers_test)
  target_compile_definitions(viewers_test PRIVATE PELORUS_NPM_MODULES="${PELORUS_NPM_DIR}/node_modules")
  add_dependencies(viewers_test pelorus_npm_packages)
endif()
