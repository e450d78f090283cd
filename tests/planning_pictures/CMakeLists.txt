# Pictures of planning (issue 13): the engine's planning drawing against hand-computed forward
# kinematics, the manual's RrtWorkspaceVisualization (4.1.4) and its Coin / OSG classes, and
# `simox render --trajectory`.
simox_add_test(test_planning_drawing SOURCES test_planning_drawing.cpp ENGINE_ONLY)
simox_add_test(test_rrt_workspace_visualization SOURCES test_rrt_workspace_visualization.cpp)
if(TARGET simox-visualization-coin)
  simox_add_test(test_coin_rrt_workspace_visualization SOURCES test_coin_rrt_workspace_visualization.cpp
    LIBS simox-visualization-coin)
endif()
if(TARGET simox-visualization-osg)
  simox_add_test(test_osg_rrt_workspace_visualization SOURCES test_osg_rrt_workspace_visualization.cpp
    LIBS simox-visualization-osg)
  if(TARGET simox)
    simox_add_test(test_render_trajectory SOURCES test_render_trajectory.cpp)
    add_dependencies(test_render_trajectory simox simox-visualization-osg)
    target_compile_definitions(test_render_trajectory PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
    # Grasps (issue 14): friction cones, and `simox render OBJECT --grasps ... --contacts`.
    simox_add_test(test_render_grasps SOURCES test_render_grasps.cpp)
    add_dependencies(test_render_grasps simox simox-visualization-osg)
    target_compile_definitions(test_render_grasps PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
  endif()
endif()
