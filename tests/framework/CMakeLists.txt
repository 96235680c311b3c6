# Framework tests: test plugins (kept out of the user's plugin folder), the ABI
# compiled as C, a plugin built by clang++/libc++, and the host end to end.
pel_add_plugin(test_nodes SOURCES plugins/test_nodes.cpp OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-plugins)
# A plugin written against the raw C ABI (C99, pedantic), built into a folder of its own so that
# a test chooses it by plugin path.
function(pel_add_c_test_plugin name source out_dir)
  add_library(${name} MODULE ${source})
  target_link_libraries(${name} PRIVATE pelorus::abi)
  set_target_properties(${name} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
    C_STANDARD 99 C_EXTENSIONS OFF LIBRARY_OUTPUT_DIRECTORY ${out_dir})
  target_compile_options(${name} PRIVATE -Wall -Wextra -pedantic)
  add_dependencies(pelorus_all_plugins ${name})
endfunction()

pel_add_c_test_plugin(pelorus_test_bad_abi plugins/bad_abi.c ${CMAKE_BINARY_DIR}/test-plugins-badabi)
pel_add_c_test_plugin(pelorus_test_old_abi plugins/bad_abi.c ${CMAKE_BINARY_DIR}/test-plugins-oldabi)
target_compile_definitions(pelorus_test_old_abi PRIVATE PEL_TEST_OLD_ABI)
# Misuses publish() and ignores every status.
pel_add_c_test_plugin(pelorus_test_raw_rogue plugins/raw_rogue.c ${CMAKE_BINARY_DIR}/test-plugins)
# Descriptors of another minor (larger ports, shorter parameters).
pel_add_c_test_plugin(pelorus_test_grown_abi plugins/grown_abi.c ${CMAKE_BINARY_DIR}/test-plugins-abi)
# Choice parameters (ABI 1.2) of a newer and an older layout; one library with a broken list.
pel_add_c_test_plugin(pelorus_test_choice plugins/choice_abi.c ${CMAKE_BINARY_DIR}/test-plugins-choice)
pel_add_c_test_plugin(pelorus_test_bad_choice plugins/choice_abi.c
  ${CMAKE_BINARY_DIR}/test-plugins-badchoice)
target_compile_definitions(pelorus_test_bad_choice PRIVATE PEL_TEST_BAD_CHOICES)

add_executable(abi_c_compile abi_c_compile.c)
target_link_libraries(abi_c_compile PRIVATE pelorus::abi)
target_compile_options(abi_c_compile PRIVATE -std=c99 -Wall -Wextra -pedantic -Werror)
add_test(NAME framework_abi_compiles_as_c99 COMMAND abi_c_compile)

# The cross-toolchain plugin is built with a custom command so that it uses a
# different compiler and standard library than the rest of the tree.
find_program(PELORUS_CLANGXX NAMES clang++ clang++-14)
if(PELORUS_CLANGXX AND EXISTS /usr/lib/llvm-14/include/c++/v1)
  set(_libcxx_out ${CMAKE_BINARY_DIR}/test-plugins-libcxx/pelorus_test_libcxx.so)
  add_custom_command(OUTPUT ${_libcxx_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/test-plugins-libcxx
    COMMAND ${PELORUS_CLANGXX} -std=c++20 -stdlib=libc++ -O1 -fPIC -shared -fvisibility=hidden
            -Wall -Wextra -I${PROJECT_SOURCE_DIR}/framework/include
            ${CMAKE_CURRENT_SOURCE_DIR}/plugins/libcxx_relay.cpp -o ${_libcxx_out}
            -Wl,--no-undefined -lc++ -lc++abi
    DEPENDS plugins/libcxx_relay.cpp ${PROJECT_SOURCE_DIR}/framework/include/pelorus/sdk/plugin.hpp
    COMMENT "Building a test plugin with clang++ and libc++")
  add_custom_target(pelorus_test_libcxx ALL DEPENDS ${_libcxx_out})
  add_dependencies(pelorus_all_plugins pelorus_test_libcxx)
endif()

pel_add_gtest(framework_test SOURCES framework_test.cpp)

# A file-based transport so that distributed runs are tested without a middleware.
pel_add_plugin(test_spool_transport SOURCES plugins/spool_transport.cpp OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-plugins)

# Hostile input and faults: crashes, hangs, silent data loss (the host, the recorder, export).
pel_add_gtest(framework_hardening_test SOURCES hardening_test.cpp LIBS pelorus::host ZLIB::ZLIB)
target_include_directories(framework_hardening_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/framework/src)

# Message types declared by plugins (ABI 1.1 schema factory): descriptors of another minor,
# and one library per malformed descriptor.
pel_add_c_test_plugin(pelorus_test_schema plugins/schema_plugin.c ${CMAKE_BINARY_DIR}/test-plugins-schema)
foreach(bad 1 2 3 4)
  pel_add_c_test_plugin(pelorus_test_bad_schema${bad} plugins/schema_plugin.c
                        ${CMAKE_BINARY_DIR}/test-plugins-schema-bad${bad})
  target_compile_definitions(pelorus_test_bad_schema${bad} PRIVATE PEL_TEST_BAD_SCHEMA=${bad})
endforeach()
pel_add_gtest(framework_schema_test SOURCES schema_test.cpp LIBS pelorus::host nlohmann_json::nlohmann_json)
target_include_directories(framework_schema_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/framework/src)

# The SDK's typed recording reader on recordings of the test plugins. Needs only the host
# and the test plugins (not every plugin, as pel_add_gtest's tests do).
if(PELORUS_BUILD_TESTS)
  add_executable(framework_recording_reader_test recording_reader_test.cpp)
  target_link_libraries(framework_recording_reader_test PRIVATE pelorus::recording GTest::gtest
                                                                GTest::gtest_main)
  target_compile_options(framework_recording_reader_test PRIVATE ${PELORUS_WARNINGS})
  target_include_directories(framework_recording_reader_test PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(framework_recording_reader_test PRIVATE
    PELORUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PELORUS_BINARY_DIR="${CMAKE_BINARY_DIR}"
    PELORUS_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
  add_dependencies(framework_recording_reader_test pelorus pelorus_test_nodes)
  gtest_discover_tests(framework_recording_reader_test DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PELORUS_BIN=$<TARGET_FILE:pelorus>")
endif()

# No function in the framework longer than 120 lines (issue 17): named parts instead.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND PELORUS_BUILD_TESTS)
  add_test(NAME framework_function_size
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function_size.py 120
                   ${PROJECT_SOURCE_DIR}/framework/src ${PROJECT_SOURCE_DIR}/framework/apps
                   ${PROJECT_SOURCE_DIR}/framework/include)
endif()

# The SDK's declarative style (port handles, bound/optional/choice parameters) via FakeHost.
pel_add_gtest(sdk_bind_test SOURCES sdk_bind_test.cpp LIBS pelorus::sdk ${CMAKE_DL_LIBS})
if(TARGET sdk_bind_test)
  target_compile_definitions(sdk_bind_test PRIVATE TEST_NODES_SO="$<TARGET_FILE:pelorus_test_nodes>")
  add_dependencies(sdk_bind_test pelorus_test_nodes)
endif()
