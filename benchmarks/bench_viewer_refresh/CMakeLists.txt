# bench_viewer_refresh: what simox-viewer does on a slider move (DrawList + in-place OSG update)
# against rebuilding the OSG scene, per robot. Scene-graph side only, no GL.
if(NOT TARGET simox-viewer-ui)
  message(STATUS "bench_viewer_refresh: skipped, simox-viewer is not built")
  return()
endif()
add_executable(bench_viewer_refresh bench_viewer_refresh.cpp)
target_link_libraries(bench_viewer_refresh PRIVATE simox-viewer-ui)
target_compile_definitions(bench_viewer_refresh PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}"
  SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}")
simox_project_target(bench_viewer_refresh)
