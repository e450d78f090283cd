# bench_dynamics: real-time factor of the physics engine plugins (issue 17) on the demo scene and
# on ArmarIII standing under position control.
add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE Simox::core)
target_compile_definitions(bench_dynamics PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}"
  SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}")
simox_project_target(bench_dynamics)
foreach(plugin simox-physics-bullet simox-physics-ode)
  if(TARGET ${plugin})
    add_dependencies(bench_dynamics ${plugin})
  endif()
endforeach()
