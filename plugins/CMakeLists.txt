# One folder per backend; each is a shared library loaded at run time by the plugin registry.
file(GLOB SIMOX_PLUGIN_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT SIMOX_PLUGIN_DIRS)
# SIMOX_BUILT_PLUGINS (global property): KIND/NAME of every plugin built; SIMOX_PLUGINS_NOT_BUILT:
# the folders that declare plugins (call simox_add_plugin) but built none (a dependency is missing
# or the option is off). Tests read both (tests/support/skip_policy.hpp): a built plugin that does
# not load fails a test, and under CI with every plugin built no test may skip for a plugin.
set(SIMOX_RECORD_PLUGINS ON)
set(not_built "")
foreach(dir ${SIMOX_PLUGIN_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    get_property(before GLOBAL PROPERTY SIMOX_BUILT_PLUGINS)
    add_subdirectory(${dir})
    get_property(after GLOBAL PROPERTY SIMOX_BUILT_PLUGINS)
    file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt listfile)
    if("${before}" STREQUAL "${after}" AND listfile MATCHES "simox_add_plugin\\(")
      list(APPEND not_built ${dir})
    endif()
  endif()
endforeach()
set(SIMOX_RECORD_PLUGINS OFF)
set_property(GLOBAL PROPERTY SIMOX_PLUGINS_NOT_BUILT "${not_built}")
