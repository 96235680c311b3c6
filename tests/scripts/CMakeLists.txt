# The repository's Python tools that generate documentation (docs/results.md, the README's
# results block) are tested like the rest: on fixtures, with their outputs checked.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND PELORUS_BUILD_TESTS)
  add_test(NAME scripts.results_table
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_table_test.py
                   ${PROJECT_SOURCE_DIR}/scripts/results_table.py)
endif()

# One component built alone (PELORUS_COMPONENTS=ipda: the framework, libs/tracking,
# libs/radar_simrad and plugins/ipda, without its tests), so that a missing entry in
# framework/cmake/PelorusComponents.cmake fails here. The scratch build goes beside this build
# folder (build-ipda) and stays there (incremental on the next run); at the same depth its
# compilations are ccache hits of this build's where ccache does not hash the folder
# (CCACHE_NOHASHDIR=1, as .ci/run sets).
if(PELORUS_BUILD_TESTS)
  get_filename_component(_pel_build_parent "${CMAKE_BINARY_DIR}" DIRECTORY)
  add_test(NAME components.ipda
           COMMAND ${CMAKE_COMMAND} -E env PELORUS_COMPONENTS_DIR=${_pel_build_parent}
                   bash ${PROJECT_SOURCE_DIR}/scripts/components.sh --build --no-tests ipda)
  set_tests_properties(components.ipda PROPERTIES TIMEOUT 1200 RUN_SERIAL ON)
endif()
