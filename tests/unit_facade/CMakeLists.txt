simox_add_test(test_facade SOURCES
  test_robot.cpp
  test_robot_node_set.cpp
  test_robot_config_eef.cpp
  test_grasp.cpp
  test_objects.cpp
  test_scene_trajectory.cpp
  test_runtime_environment.cpp)
