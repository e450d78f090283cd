# Physics engines (issue 17): each plugin against closed-form answers, against each other, on the
# demo scene, and the checks of bad input; SimDynamics' facade; `simox simulate`. A test of an
# engine that was not built skips, naming it.
simox_add_test(test_physics ENGINE_ONLY
  SOURCES test_analytic.cpp test_scene_world.cpp test_engines_agree.cpp test_engine_selection.cpp)
simox_add_test(test_sim_dynamics SOURCES test_sim_dynamics.cpp)
set(SIMOX_PHYSICS_TESTS test_physics test_sim_dynamics)
if(TARGET simox)
  find_package(nlohmann_json 3 REQUIRED)
  simox_add_test(test_simulate_command SOURCES test_simulate_command.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_simulate_command simox)
  target_compile_definitions(test_simulate_command PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
  list(APPEND SIMOX_PHYSICS_TESTS test_simulate_command)
endif()
foreach(test ${SIMOX_PHYSICS_TESTS})
  foreach(plugin simox-physics-bullet simox-physics-ode)
    if(TARGET ${plugin})
      add_dependencies(${test} ${plugin})
    endif()
  endforeach()
endforeach()
