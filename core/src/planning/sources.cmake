# Planning: the robot state validity checker on the collision world (the planners themselves are
# robot-agnostic and live in their headers and plugins).
target_sources(simox-core PRIVATE ${CMAKE_CURRENT_LIST_DIR}/robot_state_validity_checker.cpp)
