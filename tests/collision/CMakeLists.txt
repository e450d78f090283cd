# Collision: exact primitives, the pqp backend against brute force, all backends against each
# other and FCL's recorded answers, bad input, threads, the facade and the manual's 3.2.5.
# The engine alone (ENGINE_ONLY: the facade's headers are not on the include path).
simox_add_test(test_collision ENGINE_ONLY
  SOURCES test_triangle_tests.cpp test_rss_distance.cpp test_pqp_backend.cpp test_broadphase.cpp
          test_bad_input.cpp)
simox_add_test(test_collision_backends
  SOURCES test_backends_agree.cpp test_parallel.cpp test_contact_depth.cpp)
simox_add_test(test_collision_facade
  SOURCES test_collision_checker.cpp test_manual_collision.cpp test_self_collision_filter.cpp
          test_close_actors.cpp)
# The plugins must exist before the tests that compare backends run.
foreach(plugin simox-collision-fcl simox-collision-bullet simox-mesh-loader-coin)
  if(TARGET ${plugin})
    add_dependencies(test_collision_backends ${plugin})
    add_dependencies(test_collision_facade ${plugin})
  endif()
endforeach()
# The collision world: the matrix, hand-computed verdicts, objects, bad input, sampled pairs;
# ArmarIII against brute force, every backend through the world, threads on one world.
simox_add_test(test_collision_world
  SOURCES test_collision_world.cpp test_collision_world_armar.cpp)
foreach(plugin simox-collision-fcl simox-collision-bullet simox-mesh-loader-coin)
  if(TARGET ${plugin})
    add_dependencies(test_collision_world ${plugin})
  endif()
endforeach()
