# The workspace engine (simox/workspace): maps, fills, queries, base placement, files.
simox_add_test(test_workspace ENGINE_ONLY SOURCES test_workspace.cpp test_workspace_file.cpp test_workspace_drawing.cpp
  test_workspace_index.cpp)

# `simox reach` as a user runs it; with MPI, `mpirun -n 2 simox reach build` against one process.
find_package(nlohmann_json 3 QUIET)
if(TARGET simox AND nlohmann_json_FOUND)
  simox_add_test(test_reach_command ENGINE_ONLY SOURCES test_reach_command.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_reach_command simox)
  target_compile_definitions(test_reach_command PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
    target_compile_definitions(test_reach_command PRIVATE SIMOX_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()

# `simox render ROBOT --reach MAP.bin` (voxels, cuts, base placement); skips without the osg plugin.
if(TARGET simox)
  simox_add_test(test_render_reach SOURCES test_render_reach.cpp)
  add_dependencies(test_render_reach simox)
  if(TARGET simox-visualization-osg)
    add_dependencies(test_render_reach simox-visualization-osg)
  endif()
  target_compile_definitions(test_render_reach PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()
