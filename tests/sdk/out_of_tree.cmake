# Installs Pelorus into a scratch prefix, builds examples/hello_plugin against
# it with find_package(Pelorus COMPONENTS marine) (SDK + the installed pelorus::marine),
# then runs a graph with the plugin in it.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Unspecified
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/hello_plugin -B ${WORK_DIR}/build -G Ninja
                        -DCMAKE_PREFIX_PATH=${prefix} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure of the example failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "build of the example failed:\n${out}\n${err}")
endif()
file(WRITE ${WORK_DIR}/graph.yaml "nodes:
  src: {plugin: org.pelorus.test.counter, rate_hz: 2}
  keeper: {plugin: com.example.course_keeper, params: {speed_mps: 4.5}}
connections:
  - {from: src.out, to: keeper.nav}
")
execute_process(COMMAND ${prefix}/bin/pelorus run ${WORK_DIR}/graph.yaml --duration 3 --record ${WORK_DIR}/r.mcap
                        --plugin-path ${WORK_DIR}/build --plugin-path ${BUILD_DIR}/test-plugins
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "running the example failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${prefix}/bin/pelorus export ${WORK_DIR}/r.mcap --topic /keeper/guidance --format csv
                OUTPUT_VARIABLE csv RESULT_VARIABLE rc)
string(REGEX MATCHALL "\n[0-9]+,[0-9]+,[^\n]*,4.5," rows "${csv}")
list(LENGTH rows n)
if(NOT n EQUAL 7)
  message(FATAL_ERROR "expected 7 guidance messages at 4.5 m/s, got ${n}:\n${csv}")
endif()
# The example's choice parameter: the host refuses a value outside it, naming the allowed ones.
file(WRITE ${WORK_DIR}/bad.yaml "nodes:
  src: {plugin: org.pelorus.test.counter, rate_hz: 2}
  keeper: {plugin: com.example.course_keeper, params: {hold: sideways}}
connections:
  - {from: src.out, to: keeper.nav}
")
execute_process(COMMAND ${prefix}/bin/pelorus validate ${WORK_DIR}/bad.yaml
                        --plugin-path ${WORK_DIR}/build --plugin-path ${BUILD_DIR}/test-plugins
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "bad.yaml:3:[0-9]+: node 'keeper': parameter 'hold' = 'sideways' is not one of: heading, course")
  message(FATAL_ERROR "validate should refuse hold: sideways (${rc}):\n${out}\n${err}")
endif()
message(STATUS "out-of-tree plugin built with find_package(Pelorus) and run: ${n} messages")
