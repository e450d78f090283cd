# bench_meshes: load time of the ArmarIII (Simox XML) and Panda (URDF) meshes.
if(NOT TARGET simox-mesh-loader-coin OR NOT TARGET simox-mesh-loader-assimp)
  message(STATUS "bench_meshes: skipped, needs the coin and assimp mesh-loader plugins")
  return()
endif()
add_executable(bench_meshes bench_meshes.cpp)
target_link_libraries(bench_meshes PRIVATE Simox::VirtualRobot simox-mesh-loader-coin simox-mesh-loader-assimp)
target_compile_definitions(bench_meshes PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}")
simox_project_target(bench_meshes)
