# The `analytic` IK-solver plugin: closed-form IK for chains of known geometry families.
option(SIMOX_PLUGIN_IK_ANALYTIC "Build the analytic IK-solver plugin" ON)
if(NOT SIMOX_PLUGIN_IK_ANALYTIC)
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin)
endif()
# Every source under src/ (one file per family).
file(GLOB SIMOX_IK_ANALYTIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
simox_add_plugin(NAME analytic KIND ik-solver TARGET simox-ik-solver-analytic
  SOURCES ${SIMOX_IK_ANALYTIC_SOURCES})
include(GenerateExportHeader)
generate_export_header(simox-ik-solver-analytic BASE_NAME SIMOX_IK_ANALYTIC
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/ik_analytic/export.hpp)
target_include_directories(simox-ik-solver-analytic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::ik-solver-analytic ALIAS simox-ik-solver-analytic)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
