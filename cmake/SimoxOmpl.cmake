# simox_find_ompl(): defines the imported target simox::ompl (OMPL's headers as system headers
# and libompl) when OMPL is installed, and nothing otherwise. OMPL's config (Debian libompl-dev)
# sets variables only; it lists Boost libraries (and ODE) beside libompl, but libompl.so brings
# its own and their -dev packages need not be installed, so only libompl itself is linked.
include_guard(GLOBAL)

function(simox_find_ompl)
  if(TARGET simox::ompl)
    return()
  endif()
  find_package(ompl QUIET)
  if(NOT OMPL_FOUND)
    return()
  endif()
  set(library "")
  foreach(lib ${OMPL_LIBRARIES})
    get_filename_component(lib_name ${lib} NAME)
    if(lib_name MATCHES "^libompl\\." AND EXISTS ${lib})
      set(library ${lib})
    endif()
  endforeach()
  if(NOT library)
    return()
  endif()
  add_library(simox::ompl INTERFACE IMPORTED GLOBAL)
  set_target_properties(simox::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${library}")
  set(SIMOX_OMPL_VERSION ${OMPL_VERSION} CACHE INTERNAL "OMPL version found by simox_find_ompl")
endfunction()
