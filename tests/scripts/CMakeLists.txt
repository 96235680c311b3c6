# The repository's Python tools that generate documentation (docs/results.md, the README's
# results block) are tested like the rest: on fixtures, with their outputs checked.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND PELORUS_BUILD_TESTS)
  add_test(NAME scripts.results_table
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/results_table_test.py
                   ${PROJECT_SOURCE_DIR}/scripts/results_table.py)
endif()
