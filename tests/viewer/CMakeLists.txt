# The viewer: the program (screenshot mode, errors) and its window (sliders, panels, menus).
if(NOT TARGET simox-viewer)
  message(STATUS "tests/viewer: skipped, simox-viewer is not built")
  return()
endif()
simox_add_test(test_viewer_app SOURCES test_viewer_app.cpp)
target_compile_definitions(test_viewer_app PRIVATE SIMOX_VIEWER_EXECUTABLE="$<TARGET_FILE:simox-viewer>")
add_dependencies(test_viewer_app simox-viewer)

simox_add_test(test_viewer_window SOURCES test_viewer_window.cpp test_viewer_options.cpp LIBS simox-viewer-ui)

# The planning panel's logic (PlanningSession): needs no display.
simox_add_test(test_planning_session SOURCES test_planning_session.cpp LIBS simox-viewer-ui)

# The grasp-planning panel's logic (GraspPlanningSession): needs no display.
simox_add_test(test_grasp_planning_session SOURCES test_grasp_planning_session.cpp LIBS simox-viewer-ui)
if(TARGET simox-mesh-loader-coin)
  add_dependencies(test_grasp_planning_session simox-mesh-loader-coin)
endif()

# The reachability panel's logic (ReachabilitySession): needs no display.
simox_add_test(test_reachability_session SOURCES test_reachability_session.cpp LIBS simox-viewer-ui)
