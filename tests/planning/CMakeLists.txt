# Planning: the state space, edge checking against a dense check, every built-in planner on the
# maze with a narrow passage, determinism, bad requests, path post-processing (Simox's own case).
# The engine alone: planners know nothing of robots.
simox_add_test(test_planning ENGINE_ONLY
  SOURCES test_state_space.cpp test_motion_validator.cpp test_planners.cpp
          test_path_shortcutting.cpp test_grasp_rrt.cpp)

# The clearance-certified validator on the Panda shelf of bench_planning (skips without ../shared).
simox_add_test(test_clearance_panda SOURCES test_clearance_panda.cpp)
