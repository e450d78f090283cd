# Saba (the manual's chapter 4): CSpace, planners and post-processing over simox::planning.
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/CSpace.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CSpaceSampled.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CSpacePath.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CSpaceTree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MotionPlanner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Rrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GraspIkRrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GraspRrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ShortcutProcessor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RrtWorkspaceVisualization.cpp)
