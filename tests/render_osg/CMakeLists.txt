# The osg visualization plugin: scene graphs, offscreen pictures (EGL, no X server needed) against
# analytic projections, robots, and `simox render`.
if(NOT TARGET simox-visualization-osg)
  return()
endif()
simox_add_test(test_render_osg
  SOURCES test_osg_scene_graph.cpp test_osg_render.cpp test_osg_robots.cpp test_render_command.cpp
  LIBS simox-visualization-osg)
if(TARGET simox-mesh-loader-coin)
  # ArmarIII's meshes are Open Inventor files.
  add_dependencies(test_render_osg simox-mesh-loader-coin)
endif()
if(TARGET simox)
  add_dependencies(test_render_osg simox)
  target_compile_definitions(test_render_osg PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()
