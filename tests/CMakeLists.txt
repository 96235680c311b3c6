# Framework and end-to-end tests live here; plugin unit tests live in their plugin folders.
file(GLOB _test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS _test_dirs)
  if(EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
