# libsimox-osg-qt: VirtualRobot::OSGViewerWidget, an OpenSceneGraph view in a Qt5 widget (the
# manual's osgViewerWidget). A plain library, not a run-time plugin: programs link it.
option(SIMOX_OSG_QT "Build the OpenSceneGraph Qt widget (simox-osg-qt)" ON)
if(NOT SIMOX_OSG_QT)
  return()
endif()
find_package(Qt5 5.9 COMPONENTS Widgets QUIET)
if(NOT TARGET Qt5::Widgets)
  message(STATUS "OSG Qt widget (simox-osg-qt): skipped, Qt5 Widgets not found (install qtbase5-dev)")
  return()
endif()
find_package(OpenSceneGraph 3.4 QUIET COMPONENTS osgViewer osgGA osgDB osgUtil)
find_package(OpenGL QUIET)
if(NOT OPENSCENEGRAPH_FOUND OR NOT TARGET OpenGL::GL)
  message(STATUS "OSG Qt widget (simox-osg-qt): skipped, OpenSceneGraph or OpenGL not found (install libopenscenegraph-dev)")
  return()
endif()

add_library(simox-osg-qt SHARED
  src/osg_viewer_widget.cpp
  include/simox/plugins/osg_qt/osg_viewer_widget.hpp)
add_library(Simox::osg-qt ALIAS simox-osg-qt)
set_target_properties(simox-osg-qt PROPERTIES AUTOMOC ON OUTPUT_NAME simox-osg-qt EXPORT_NAME osg-qt
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
include(GenerateExportHeader)
generate_export_header(simox-osg-qt BASE_NAME SIMOX_OSG_QT
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/plugins/osg_qt/export.hpp)
target_include_directories(simox-osg-qt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(simox-osg-qt SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(simox-osg-qt PUBLIC Simox::core Qt5::Widgets ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)
simox_project_target(simox-osg-qt)

# Its own export set: Simox's package config does not look for Qt5. Users of an install write
#   find_package(Simox 3) find_package(Qt5 COMPONENTS Widgets) find_package(OpenGL)
#   include("${Simox_DIR}/SimoxOsgQtTargets.cmake")   # -> Simox::osg-qt
install(TARGETS simox-osg-qt EXPORT SimoxOsgQtTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT SimoxOsgQtTargets NAMESPACE Simox:: FILE SimoxOsgQtTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Simox)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
message(STATUS "OSG Qt widget (simox-osg-qt): enabled (Qt ${Qt5Widgets_VERSION}, OpenSceneGraph ${OPENSCENEGRAPH_VERSION})")
