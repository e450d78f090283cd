# The coin visualization plugin: scene graphs, offscreen pictures (headless: Xvfb when there is
# no display), CoinVisualization, and the same scenes drawn by osg and coin agreeing.
if(NOT TARGET simox-visualization-coin)
  return()
endif()
simox_add_test(test_render_coin
  SOURCES test_coin_scene_graph.cpp test_coin_render.cpp test_coin_visualization.cpp test_backends_agree.cpp
  LIBS simox-visualization-coin)
# ArmarIII's meshes need the coin mesh loader; the comparison needs osg, when it is built.
add_dependencies(test_render_coin simox-mesh-loader-coin)
if(TARGET simox-visualization-osg)
  add_dependencies(test_render_coin simox-visualization-osg)
  # With osg in the build the comparison must run: a missing plugin is then a failure, not a skip.
  target_compile_definitions(test_render_coin PRIVATE SIMOX_TEST_OSG_IS_BUILT=1)
endif()
