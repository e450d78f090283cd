# libsimox-virtualrobot: the manual's API (namespace VirtualRobot, the original header paths such as
# <VirtualRobot/Robot.h>), a thin stateful layer over the engine (libsimox-core). Its own target
# and include folder, so that the engine cannot include it: a wrong include fails to compile.
add_library(simox-virtualrobot SHARED)
add_library(Simox::VirtualRobot ALIAS simox-virtualrobot)
set_target_properties(simox-virtualrobot PROPERTIES OUTPUT_NAME simox-virtualrobot
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME VirtualRobot)

include(GenerateExportHeader)
generate_export_header(simox-virtualrobot BASE_NAME SIMOX_FACADE
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/VirtualRobot/export.h)

target_include_directories(simox-virtualrobot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(simox-virtualrobot PUBLIC Simox::core)
simox_project_target(simox-virtualrobot)

# Each module lists its own sources in a sources.cmake beside them.
file(GLOB_RECURSE SIMOX_FACADE_SOURCE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sources.cmake)
list(SORT SIMOX_FACADE_SOURCE_LISTS)
foreach(list_file ${SIMOX_FACADE_SOURCE_LISTS})
  include(${list_file})
endforeach()

install(TARGETS simox-virtualrobot EXPORT SimoxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
