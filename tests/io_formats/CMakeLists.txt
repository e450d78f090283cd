# Robot description formats (issue 16): the URDF, SRDF and MJCF readers, the URDF writer and the
# round trips through Simox XML; the engine alone, mesh-loader plugins loaded from this build.
simox_add_test(test_io_formats ENGINE_ONLY SOURCES test_urdf_reader.cpp test_mjcf_reader.cpp test_format_round_trips.cpp)
if(TARGET simox-mesh-loader-assimp)
  add_dependencies(test_io_formats simox-mesh-loader-assimp)
endif()
