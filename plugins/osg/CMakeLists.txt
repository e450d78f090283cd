# The `osg` visualization plugin: OpenSceneGraph scene graphs for DrawLists (used by the Qt viewer
# through the public headers) and offscreen rendering without a window (`simox render`, tests).
option(SIMOX_PLUGIN_OSG "Build the osg visualization plugin (OpenSceneGraph, offscreen rendering)" ON)
if(NOT SIMOX_PLUGIN_OSG)
  return()
endif()
find_package(OpenSceneGraph 3.4 QUIET COMPONENTS osgViewer osgGA osgText osgUtil osgDB)
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
if(NOT OpenSceneGraph_FOUND)
  message(STATUS "Plugin osg (visualization): skipped, OpenSceneGraph not found (install libopenscenegraph-dev)")
  return()
endif()
if(NOT COMMAND simox_add_plugin)
  include(SimoxPlugin OPTIONAL)
endif()
if(NOT COMMAND simox_add_plugin)
  message(STATUS "Plugin osg (visualization): skipped, cmake/SimoxPlugin.cmake is not available yet")
  return()
endif()

set(osg_egl_libs "")
set(osg_egl_definition SIMOX_OSG_HAVE_EGL=0)
if(TARGET OpenGL::EGL)
  set(osg_egl_libs OpenGL::EGL)
  set(osg_egl_definition SIMOX_OSG_HAVE_EGL=1)
endif()

simox_add_plugin(NAME osg KIND visualization TARGET simox-visualization-osg
  SOURCES src/osg_scene_graph.cpp src/osg_visualization.cpp src/offscreen_context.cpp src/osg_backend.cpp
          src/osg_rrt_workspace_visualization.cpp src/plugin.cpp
  LIBS Simox::VirtualRobot ${OPENSCENEGRAPH_LIBRARIES} ${osg_egl_libs})
target_compile_definitions(simox-visualization-osg PRIVATE ${osg_egl_definition})
include(GenerateExportHeader)
generate_export_header(simox-visualization-osg BASE_NAME SIMOX_OSG
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/osg/export.hpp)
target_include_directories(simox-visualization-osg SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_include_directories(simox-visualization-osg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(Simox::visualization-osg ALIAS simox-visualization-osg)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "Plugin osg (visualization): enabled (OpenSceneGraph ${OPENSCENEGRAPH_VERSION}, EGL: ${osg_egl_definition})")
