# bench_robot_load: RobotIO::loadRobot time (structure only, and full with meshes).
add_executable(bench_robot_load bench_robot_load.cpp)
target_link_libraries(bench_robot_load PRIVATE Simox::VirtualRobot)
target_compile_definitions(bench_robot_load PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}")
simox_project_target(bench_robot_load)
