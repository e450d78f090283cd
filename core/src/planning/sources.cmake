# Planning: the interface (spaces, motions, goals, termination, the planner base), the built-in
# planners (rrt, birrt, ik-rrt), path post-processing, and the robot side (joint spaces, the
# validity checker on the collision world, IK goal sampling). The planners know nothing of robots.
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/state_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motion_validator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/clearance_motion_validator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_clearance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/space_information.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_shortcutting.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planners/rrt_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planners/rrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planners/birrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planners/grasp_rrt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_grasp_evaluator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_state_space.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ik_goal_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_state_validity_checker.cpp)
