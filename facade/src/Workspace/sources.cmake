# The manual's workspace classes (VirtualRobot/Workspace): reachability and manipulability maps,
# the manipulability measures, base placement; thin wrappers over simox/workspace.
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/WorkspaceRepresentation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PoseQualityManipulability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/WorkspaceGrid.cpp)
