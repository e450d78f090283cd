target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/default_mesh_loaders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RobotIO.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_facade.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_geometry_sources.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ObjectIO.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneIO.cpp)
