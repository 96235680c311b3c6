# plugins/jipda: JIPDA multi-target tracker (joint association over clusters of tracks sharing
# plots). Shares the IPDA core's track management and parameter set (plugins/ipda) and the
# models of libs/tracking; only the association step is its own.

add_library(pelorus_jipda_core STATIC src/core/jipda.cpp)
target_include_directories(pelorus_jipda_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pelorus_jipda_core PUBLIC pelorus_ipda_core pelorus::tracking)
target_compile_options(pelorus_jipda_core PRIVATE ${PELORUS_WARNINGS})

if(COMMAND pel_add_plugin)
  pel_add_plugin(jipda
    SOURCES src/plugin/plugin.cpp
    MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/jipda.plugin.yaml
    LIBS pelorus_jipda_core)
endif()

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(jipda_core_test SOURCES test/jipda_test.cpp LIBS pelorus_jipda_core)
  # The scenes of the IPDA tests (plots, scans, parameters), so both trackers get the same input.
  target_include_directories(jipda_core_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ipda/test)
  pel_add_gtest(jipda_e2e_test SOURCES test/e2e_test.cpp LIBS pelorus_jipda_core)
  if(TARGET pelorus_jipda)
    add_dependencies(jipda_e2e_test pelorus pelorus_jipda pelorus_ipda)
  endif()
endif()
