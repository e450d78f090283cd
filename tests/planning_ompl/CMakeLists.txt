# The ompl planner plugin: every algorithm on the 2-D maze with its narrow passage, the checks it
# counts, wrapping dimensions, goals, termination, planner data, determinism, bad algorithm
# names and selection through a TOML config. Without OMPL the plugin is not built and the tests
# skip (SIMOX_HAVE_OMPL_PLUGIN=0).
# Through the plugin registry, as a program selecting it by config gets it (not linked).
simox_add_test(test_ompl_planner ENGINE_ONLY SOURCES test_ompl_planner.cpp)
target_include_directories(test_ompl_planner PRIVATE ${CMAKE_SOURCE_DIR}/tests/planning)
if(TARGET simox-planner-ompl)
  add_dependencies(test_ompl_planner simox-planner-ompl)
  target_compile_definitions(test_ompl_planner PRIVATE SIMOX_HAVE_OMPL_PLUGIN=1)
else()
  target_compile_definitions(test_ompl_planner PRIVATE SIMOX_HAVE_OMPL_PLUGIN=0)
endif()
