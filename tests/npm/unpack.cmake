# cmake -DSRC=tests/npm -DDEST=build/npm -P unpack.cmake
# Unpacks every tarball of packages.txt into DEST/node_modules/NAME (npm's flat layout), so
# node finds the packages with NODE_PATH=DEST/node_modules, offline.
file(STRINGS "${SRC}/packages.txt" lines REGEX "^[^#]")
file(REMOVE_RECURSE "${DEST}/node_modules" "${DEST}/tmp")
foreach(line IN LISTS lines)
  string(REGEX MATCHALL "[^ \t]+" f "${line}")
  list(GET f 0 name)
  list(GET f 1 tarball)
  file(ARCHIVE_EXTRACT INPUT "${SRC}/${tarball}" DESTINATION "${DEST}/tmp/${tarball}")
  get_filename_component(parent "${DEST}/node_modules/${name}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(RENAME "${DEST}/tmp/${tarball}/package" "${DEST}/node_modules/${name}")
endforeach()
file(REMOVE_RECURSE "${DEST}/tmp")
file(TOUCH "${DEST}/unpacked.stamp")
