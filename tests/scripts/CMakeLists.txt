# The repository's Python tools that generate documentation (docs/results.md, the README's
# results block) are tested like the rest: on fixtures, with their outputs checked.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND PELORUS_BUILD_TESTS)
  add_test(NAME scripts.results_table
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_table_test.py
                   ${PROJECT_SOURCE_DIR}/scripts/results_table.py)
endif()

# One component built alone (PELORUS_COMPONENTS=ipda: the framework, libs/tracking,
# libs/radar_simrad and plugins/ipda with its tests), so that a missing entry in
# framework/cmake/PelorusComponents.cmake fails here. The scratch build stays in the build tree
# (incremental on the next run); compilations are mostly ccache hits of the main build.
if(PELORUS_BUILD_TESTS)
  add_test(NAME components.ipda
           COMMAND ${CMAKE_COMMAND} -E env PELORUS_COMPONENTS_DIR=${CMAKE_BINARY_DIR}/components
                   bash ${PROJECT_SOURCE_DIR}/scripts/components.sh --build ipda)
  set_tests_properties(components.ipda PROPERTIES TIMEOUT 1200 RUN_SERIAL ON)
endif()
