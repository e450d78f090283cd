# Physics engines (issue 17): each plugin against closed-form answers, against each other, on the
# demo scene, and the checks of bad input. A test of an engine that was not built skips, naming it.
simox_add_test(test_physics ENGINE_ONLY
  SOURCES test_analytic.cpp test_scene_world.cpp test_engines_agree.cpp)
foreach(plugin simox-physics-bullet simox-physics-ode)
  if(TARGET ${plugin})
    add_dependencies(test_physics ${plugin})
  endif()
endforeach()
