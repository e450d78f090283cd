# The manual's collision checker and CDManager, and the engine's collision world made from the
# manual's robots, scenes and obstacles (CollisionModel.cpp is listed by the facade's
# core/src/VirtualRobot/sources.cmake).
target_sources(simox-virtualrobot PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/CollisionChecker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CDManager.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SelfCollisionFilter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneCollisionWorld.cpp)
