# Grasping: closing a hand with contacts in a hand world, the quality measures (6-D wrench
# spaces through qhull's reentrant C library), approach generation and the grasp planner.
find_package(Qhull REQUIRED CONFIG)
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/hand_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/close_actors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grasp_contact.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grasp_quality_measure.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wrench_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wrench_space_measures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/builtin_quality_measures.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surface_normal_approach.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grasp_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/outward_normals.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grasp_set_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/grasp_pose_uncertainty.cpp)
target_link_libraries(simox-core PRIVATE Qhull::qhull_r)
