# The `coin` mesh-loader plugin: Open Inventor and VRML through Coin3D.
option(SIMOX_PLUGIN_COIN "Build the coin mesh-loader plugin (Open Inventor / VRML via Coin3D)" ON)
if(NOT SIMOX_PLUGIN_COIN)
  return()
endif()
find_package(Coin CONFIG QUIET)
if(NOT TARGET Coin::Coin)
  message(STATUS "Plugin coin (mesh loader): skipped, Coin3D not found (install libcoin-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin OPTIONAL)
endif()
if(NOT COMMAND simox_add_plugin)
  message(STATUS "Plugin coin (mesh loader): skipped, cmake/SimoxPlugin.cmake is not available yet")
  return()
endif()

simox_add_plugin(NAME coin KIND mesh-loader TARGET simox-mesh-loader-coin
  SOURCES src/coin_mesh_loader.cpp src/plugin.cpp
  LIBS Coin::Coin)
include(GenerateExportHeader)
generate_export_header(simox-mesh-loader-coin BASE_NAME SIMOX_COIN
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/coin/export.hpp)
target_include_directories(simox-mesh-loader-coin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::mesh-loader-coin ALIAS simox-mesh-loader-coin)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin coin (mesh loader): enabled (Coin ${Coin_VERSION})")
