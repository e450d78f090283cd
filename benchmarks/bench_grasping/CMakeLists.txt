# bench_grasping: grasp evaluation (closeActors + contacts + wrench-space quality), the object
# wrench space and planned grasps per second with ArmarIII's left hand on the shared objects.
add_executable(bench_grasping bench_grasping.cpp)
target_link_libraries(bench_grasping PRIVATE Simox::VirtualRobot Threads::Threads)
target_compile_definitions(bench_grasping PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}")
simox_project_target(bench_grasping)
if(TARGET simox-mesh-loader-coin)
  add_dependencies(bench_grasping simox-mesh-loader-coin)
endif()
