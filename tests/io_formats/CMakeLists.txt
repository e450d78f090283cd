# Robot description formats (issue 16): the URDF, SRDF and MJCF readers, the URDF writer and the
# round trips through Simox XML; the engine alone, mesh-loader plugins loaded from this build.
simox_add_test(test_io_formats ENGINE_ONLY SOURCES test_urdf_reader.cpp test_mjcf_reader.cpp test_format_round_trips.cpp
               test_multi_dof_formats.cpp)
if(TARGET simox-mesh-loader-assimp)
  add_dependencies(test_io_formats simox-mesh-loader-assimp)
endif()
# `simox convert` and the model commands on URDF/MJCF files.
if(TARGET simox)
  find_package(nlohmann_json 3 REQUIRED)
  simox_add_test(test_convert_command SOURCES test_convert_command.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_convert_command simox)
  if(TARGET simox-mesh-loader-assimp)
    add_dependencies(test_convert_command simox-mesh-loader-assimp)
  endif()
  target_compile_definitions(test_convert_command PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()
