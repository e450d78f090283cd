# The `assimp` mesh-loader plugin: COLLADA, PLY, 3DS, glTF, ... through the Open Asset Import Library.
option(SIMOX_PLUGIN_ASSIMP "Build the assimp mesh-loader plugin (COLLADA, PLY, 3DS, glTF, ... via assimp)" ON)
if(NOT SIMOX_PLUGIN_ASSIMP)
  return()
endif()
find_package(assimp CONFIG QUIET)
if(NOT TARGET assimp::assimp)
  message(STATUS "Plugin assimp (mesh loader): skipped, assimp not found (install libassimp-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin OPTIONAL)
endif()
if(NOT COMMAND simox_add_plugin)
  message(STATUS "Plugin assimp (mesh loader): skipped, cmake/SimoxPlugin.cmake is not available yet")
  return()
endif()

simox_add_plugin(NAME assimp KIND mesh-loader TARGET simox-mesh-loader-assimp
  SOURCES src/assimp_mesh_loader.cpp src/plugin.cpp
  LIBS assimp::assimp)
include(GenerateExportHeader)
generate_export_header(simox-mesh-loader-assimp BASE_NAME SIMOX_ASSIMP
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/assimp/export.hpp)
target_include_directories(simox-mesh-loader-assimp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::mesh-loader-assimp ALIAS simox-mesh-loader-assimp)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin assimp (mesh loader): enabled (assimp ${assimp_VERSION})")
