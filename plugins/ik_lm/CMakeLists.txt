# The `lm` IK-solver plugin: Levenberg-Marquardt with joint limits and random restarts.
option(SIMOX_PLUGIN_IK_LM "Build the lm IK-solver plugin" ON)
if(NOT SIMOX_PLUGIN_IK_LM)
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin)
endif()
simox_add_plugin(NAME lm KIND ik-solver TARGET simox-ik-solver-lm
  SOURCES src/lm_ik_solver.cpp src/plugin.cpp)
include(GenerateExportHeader)
generate_export_header(simox-ik-solver-lm BASE_NAME SIMOX_IK_LM
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/ik_lm/export.hpp)
target_include_directories(simox-ik-solver-lm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::ik-solver-lm ALIAS simox-ik-solver-lm)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
