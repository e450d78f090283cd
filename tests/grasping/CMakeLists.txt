# Grasping: the wrench-space measures against hand-computed hulls (engine alone); closing hands
# in the engine and through the facade, on every collision backend.
simox_add_test(test_grasp_quality ENGINE_ONLY SOURCES test_wrench_space.cpp)
simox_add_test(test_grasp_closing SOURCES test_close_actors_backends.cpp)
# The plugins must exist before the tests that compare backends run.
foreach(plugin simox-collision-fcl simox-collision-bullet simox-mesh-loader-coin)
  if(TARGET ${plugin})
    add_dependencies(test_grasp_closing ${plugin})
  endif()
endforeach()
simox_add_test(test_grasp_planner SOURCES test_grasp_planner.cpp test_close_actors_clearance.cpp)
if(TARGET simox-mesh-loader-coin)
  add_dependencies(test_grasp_planner simox-mesh-loader-coin)
endif()
simox_add_test(test_grasp_set_file ENGINE_ONLY SOURCES test_grasp_set_file.cpp)
# The planner on two threads, engine only: `make tsan` runs it (its name has "Thread").
simox_add_test(test_grasp_threads ENGINE_ONLY SOURCES test_grasp_threads.cpp)
