# The `ompl` planner plugin: OMPL 1.5's geometric planners (Debian libompl-dev) behind the planner
# interface, the algorithm a parameter. Optional: without OMPL it is skipped and its tests skip.
option(SIMOX_PLUGIN_OMPL "Build the ompl planner plugin (OMPL 1.5)" ON)
if(NOT SIMOX_PLUGIN_OMPL)
  return()
endif()
include(SimoxOmpl)
simox_find_ompl()
if(NOT TARGET simox::ompl)
  message(STATUS "Plugin ompl (planner): skipped, OMPL not found (install libompl-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin)
endif()
simox_add_plugin(NAME ompl KIND planner TARGET simox-planner-ompl
  SOURCES src/ompl_planner.cpp src/plugin.cpp)
target_link_libraries(simox-planner-ompl PRIVATE simox::ompl)
include(GenerateExportHeader)
generate_export_header(simox-planner-ompl BASE_NAME SIMOX_OMPL
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/ompl/export.hpp)
target_include_directories(simox-planner-ompl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::planner-ompl ALIAS simox-planner-ompl)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin ompl (planner): enabled (OMPL ${SIMOX_OMPL_VERSION})")
