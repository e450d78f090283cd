# One folder per backend; each is a shared library loaded at run time by the plugin registry.
file(GLOB SIMOX_PLUGIN_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT SIMOX_PLUGIN_DIRS)
foreach(dir ${SIMOX_PLUGIN_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
