# The manual's classes (namespace VirtualRobot): a stateful facade over simox::model.
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Physics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneObject.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneObjectSet.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Robot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RobotNodeSet.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RobotConfig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Nodes/RobotNode.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Nodes/RobotNodeRevolute.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Nodes/RobotNodePrismatic.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EndEffector/EndEffector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EndEffector/EndEffectorActor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Sensor/Sensor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CollisionDetection/CollisionModel.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Visualization/VisualizationNode.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Visualization/Visualization.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Visualization/SceneDrawing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Obstacle.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ManipulationObject.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Grasping/Grasp.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Grasping/GraspSet.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Trajectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RuntimeEnvironment.cpp)

# The project's own data folder is a default data path (spec 2.1, compile-time paths).
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/RuntimeEnvironment.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}")

# Subfolders with their own lists (XML/ belongs to the loader).
foreach(sub XML)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${sub}/sources.cmake)
    include(${CMAKE_CURRENT_LIST_DIR}/${sub}/sources.cmake)
  endif()
endforeach()
