# Coin3D in Simox: two plugins in one folder, sharing one small runtime library.
#   simox-coin-runtime         the process-wide Coin lock, SoDB::init once
#   simox-mesh-loader-coin     plugin "coin", kind mesh-loader: Open Inventor / VRML via SoInput
#   simox-visualization-coin   plugin "coin", kind visualization: SoOffscreenRenderer, and the
#                              manual's CoinVisualization (getCoinVisualization())
# Both plugins may be loaded into one process (a robot's .wrl meshes, then a picture); Coin's
# global state must then be initialised once and guarded by one mutex, which is why that lives
# in a shared library of its own rather than in each plugin.
option(SIMOX_PLUGIN_COIN "Build the coin plugins (Open Inventor / VRML meshes, Coin3D rendering)" ON)
if(NOT SIMOX_PLUGIN_COIN)
  return()
endif()
find_package(Coin CONFIG QUIET)
if(NOT TARGET Coin::Coin)
  message(STATUS "Plugin coin (mesh loader, visualization): skipped, Coin3D not found (install libcoin-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin OPTIONAL)
endif()
if(NOT COMMAND simox_add_plugin)
  message(STATUS "Plugin coin: skipped, cmake/SimoxPlugin.cmake is not available yet")
  return()
endif()
include(GenerateExportHeader)

set(coin_include_dirs
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# --- the shared runtime (an ordinary library in lib/, not a plugin) -------------------------
add_library(simox-coin-runtime SHARED src/coin_runtime.cpp)
target_link_libraries(simox-coin-runtime PUBLIC Simox::core Coin::Coin)
target_include_directories(simox-coin-runtime PUBLIC ${coin_include_dirs})
generate_export_header(simox-coin-runtime BASE_NAME SIMOX_COIN_RUNTIME
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/coin/runtime_export.hpp)
set_target_properties(simox-coin-runtime PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME coin-runtime
  INSTALL_RPATH "$ORIGIN")
# Coin cannot be unloaded and loaded again in one process (SoDB::init is once per process), so
# this library, and with it Coin, stays once loaded.
target_link_options(simox-coin-runtime PRIVATE "LINKER:-z,nodelete")
simox_project_target(simox-coin-runtime)
add_library(Simox::coin-runtime ALIAS simox-coin-runtime)
install(TARGETS simox-coin-runtime EXPORT SimoxTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# --- mesh loader ------------------------------------------------------------------------------
simox_add_plugin(NAME coin KIND mesh-loader TARGET simox-mesh-loader-coin
  SOURCES src/coin_mesh_loader.cpp src/plugin.cpp
  LIBS simox-coin-runtime Coin::Coin)
generate_export_header(simox-mesh-loader-coin BASE_NAME SIMOX_COIN
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/coin/export.hpp)
target_include_directories(simox-mesh-loader-coin PUBLIC ${coin_include_dirs})
add_library(Simox::mesh-loader-coin ALIAS simox-mesh-loader-coin)

# --- visualization ----------------------------------------------------------------------------
# GL contexts come from EGL (Mesa's surfaceless platform: no X server needed), see coin_offscreen.cpp.
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
if(NOT TARGET OpenGL::EGL OR NOT TARGET OpenGL::GL)
  message(STATUS "Plugin coin (visualization): skipped, EGL/OpenGL not found (install libegl-dev libgl-dev)")
  install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  return()
endif()
simox_add_plugin(NAME coin KIND visualization TARGET simox-visualization-coin
  SOURCES
    src/coin_scene_graph.cpp
    src/coin_offscreen.cpp
    src/coin_visualization.cpp
    src/coin_rrt_workspace_visualization.cpp
    src/visualization_plugin.cpp
  LIBS Simox::VirtualRobot simox-coin-runtime Coin::Coin OpenGL::EGL OpenGL::GL)
generate_export_header(simox-visualization-coin BASE_NAME SIMOX_COIN_VISUALIZATION
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/coin/visualization_export.hpp)
target_include_directories(simox-visualization-coin PUBLIC ${coin_include_dirs})
add_library(Simox::visualization-coin ALIAS simox-visualization-coin)

install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin coin (mesh loader, visualization): enabled (Coin ${Coin_VERSION})")
