# ctest -R manifest: the committed manifest of a plugin library must be exactly what
# `pelorus plugins --manifest` generates from the compiled descriptors.
#   cmake -DBIN=pelorus -DLIB=lib.so -DFILE=plugins/x/x.plugin.yaml -DOUT=build/x.yaml -P CheckManifest.cmake
execute_process(COMMAND "${BIN}" plugins --manifest "${LIB}"
                OUTPUT_FILE "${OUT}" ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pelorus plugins --manifest ${LIB} failed (${rc}): ${err}")
endif()
execute_process(COMMAND diff -u "${FILE}" "${OUT}" OUTPUT_VARIABLE delta RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "${FILE} is stale (the library's descriptors changed); "
                      "regenerate it with scripts/manifests.sh:\n${delta}")
endif()
