find_package(nlohmann_json 3 REQUIRED)
simox_add_test(test_robot_io SOURCES test_robot_io_poses.cpp test_robot_io_shared.cpp test_robot_io_errors.cpp
  test_robot_io_round_trip.cpp LIBS nlohmann_json::nlohmann_json)
