# Which folders a partial build (PELORUS_COMPONENTS) needs. Every plugin and library names the
# libs/ and plugins/ folders its targets link or its tests load; the framework is always built.
# A folder missing here depends on nothing but the framework. The component check
# (tests/scripts/components.sh, CTest `components.configure`) configures each folder alone, so
# an entry that is missing or wrong fails there.
include_guard(GLOBAL)

set(PELORUS_DEPS_libs/scenario libs/marine)            # the tests check against the vessel model
set(PELORUS_DEPS_plugins/autopilot_pd libs/marine)
set(PELORUS_DEPS_plugins/eval libs/scenario)
set(PELORUS_DEPS_plugins/ipda libs/tracking libs/radar_simrad)  # radar_sim: tests, tools, bench
set(PELORUS_DEPS_plugins/jipda plugins/ipda libs/tracking)
set(PELORUS_DEPS_plugins/los_guidance libs/marine libs/scenario plugins/sim_world)  # test loads sim_world
set(PELORUS_DEPS_plugins/nmea libs/nmea libs/marine)
set(PELORUS_DEPS_plugins/obstacle_manager libs/scenario)
set(PELORUS_DEPS_plugins/radar_simrad libs/radar_simrad libs/scenario)
set(PELORUS_DEPS_plugins/sbmpc libs/marine libs/scenario plugins/obstacle_manager)  # chain test
set(PELORUS_DEPS_plugins/scenarios libs/scenario libs/marine)
set(PELORUS_DEPS_plugins/signalk libs/nmea libs/marine)
set(PELORUS_DEPS_plugins/sim_world libs/scenario libs/marine)

# pel_resolve_components(<out> <names>): the folders to add, libs/ first, each in sorted order.
# Empty <names> = every folder with a CMakeLists.txt. A bare name is the plugin of that name,
# else the library; `libs/x` and `plugins/x` are explicit.
function(pel_resolve_components out names)
  file(GLOB _all RELATIVE "${CMAKE_SOURCE_DIR}" LIST_DIRECTORIES true
       "${CMAKE_SOURCE_DIR}/libs/*" "${CMAKE_SOURCE_DIR}/plugins/*")
  set(_known "")
  foreach(d IN LISTS _all)
    if(EXISTS "${CMAKE_SOURCE_DIR}/${d}/CMakeLists.txt")
      list(APPEND _known ${d})
    endif()
  endforeach()
  if(NOT names)
    set(_want ${_known})
  else()
    set(_todo "")
    foreach(n IN LISTS names)
      if(n IN_LIST _known)
        list(APPEND _todo ${n})
      elseif("plugins/${n}" IN_LIST _known)
        list(APPEND _todo plugins/${n})
      elseif("libs/${n}" IN_LIST _known)
        list(APPEND _todo libs/${n})
      else()
        list(JOIN _known ", " _k)
        message(FATAL_ERROR "PELORUS_COMPONENTS: no plugin or library '${n}' (known: ${_k})")
      endif()
    endforeach()
    set(_want "")
    while(_todo)
      list(POP_FRONT _todo d)
      if(NOT d IN_LIST _want)
        list(APPEND _want ${d})
        list(APPEND _todo ${PELORUS_DEPS_${d}})
      endif()
    endwhile()
    list(JOIN _want " " _w)
    message(STATUS "PELORUS_COMPONENTS=${names}: building the framework and ${_w}")
  endif()
  set(_libs ${_want})
  list(FILTER _libs INCLUDE REGEX "^libs/")
  set(_plugins ${_want})
  list(FILTER _plugins INCLUDE REGEX "^plugins/")
  list(SORT _libs)
  list(SORT _plugins)
  set(${out} ${_libs} ${_plugins} PARENT_SCOPE)
endfunction()
