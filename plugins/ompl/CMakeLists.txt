# The `ompl` planner plugin: OMPL 1.5's geometric planners (Debian libompl-dev) behind the planner
# interface, the algorithm a parameter. Optional: without OMPL it is skipped and its tests skip.
option(SIMOX_PLUGIN_OMPL "Build the ompl planner plugin (OMPL 1.5)" ON)
if(NOT SIMOX_PLUGIN_OMPL)
  return()
endif()
find_package(ompl QUIET)
# OMPL's config lists Boost libraries (and ODE) beside libompl; libompl.so brings its own, and
# their -dev packages need not be installed, so only libompl itself is linked.
set(SIMOX_OMPL_LIBRARY "")
foreach(lib ${OMPL_LIBRARIES})
  get_filename_component(lib_name ${lib} NAME)
  if(lib_name MATCHES "^libompl\\." AND EXISTS ${lib})
    set(SIMOX_OMPL_LIBRARY ${lib})
  endif()
endforeach()
if(NOT OMPL_FOUND OR NOT SIMOX_OMPL_LIBRARY)
  message(STATUS "Plugin ompl (planner): skipped, OMPL not found (install libompl-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin)
endif()
simox_add_plugin(NAME ompl KIND planner TARGET simox-planner-ompl
  SOURCES src/ompl_planner.cpp src/plugin.cpp)
# OMPL's config sets variables only (no imported target); its headers are system headers here.
target_include_directories(simox-planner-ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(simox-planner-ompl PRIVATE ${SIMOX_OMPL_LIBRARY})
include(GenerateExportHeader)
generate_export_header(simox-planner-ompl BASE_NAME SIMOX_OMPL
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/ompl/export.hpp)
target_include_directories(simox-planner-ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::planner-ompl ALIAS simox-planner-ompl)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin ompl (planner): enabled (OMPL ${OMPL_VERSION})")
