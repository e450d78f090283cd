# simox-viewer: robots, objects and scenes in a Qt5 window through OpenSceneGraph (docs/viewer.md).
# The window's pieces are a static library so the tests can build the window themselves.
if(NOT TARGET simox-osg-qt)
  message(STATUS "simox-viewer: skipped, needs simox-osg-qt (Qt5 and OpenSceneGraph)")
  return()
endif()
if(NOT TARGET simox-visualization-osg)
  message(STATUS "simox-viewer: skipped, needs the osg visualization plugin (SIMOX_PLUGIN_OSG)")
  return()
endif()
# AUTOMOC needs Qt in this directory's scope too.
find_package(Qt5 5.9 COMPONENTS Widgets REQUIRED)

add_library(simox-viewer-ui STATIC
  loaded_model.cpp
  viewer_options.cpp
  model_tree.cpp
  joint_panel.cpp
  eef_panel.cpp
  grasp_panel.cpp
  planning_session.cpp
  planning_panel.cpp
  grasp_planning_session.cpp
  grasp_planning_panel.cpp
  background_task.cpp
  reachability_session.cpp
  reachability_panel.cpp
  main_window.cpp
  screenshot_run.cpp)
set_target_properties(simox-viewer-ui PROPERTIES AUTOMOC ON)
target_include_directories(simox-viewer-ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The file-kind detection, --set, --mode and sizes read as the simox tool reads them.
target_link_libraries(simox-viewer-ui PUBLIC simox-app-common Simox::VirtualRobot Simox::osg-qt Simox::visualization-osg)
simox_project_target(simox-viewer-ui)

add_executable(simox-viewer main.cpp ${SIMOX_SANITIZER_DEFAULTS})
target_link_libraries(simox-viewer PRIVATE simox-viewer-ui)
# bin/ -> lib/ and lib/simox/plugins (the osg plugin is linked directly).
set_target_properties(simox-viewer PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../${CMAKE_INSTALL_LIBDIR}/simox/plugins")
simox_project_target(simox-viewer)
install(TARGETS simox-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Mesh formats come from run-time plugins (ArmarIII's .iv/.wrl need coin): build them with the viewer.
foreach(loader simox-mesh-loader-coin simox-mesh-loader-assimp)
  if(TARGET ${loader})
    add_dependencies(simox-viewer ${loader})
  endif()
endforeach()
