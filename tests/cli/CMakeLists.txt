# The model commands of the `simox` tool (info, fk, demo), run as a user runs them.
if(TARGET simox)
  find_package(nlohmann_json 3 REQUIRED)
  simox_add_test(test_model_commands SOURCES test_model_commands.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_model_commands simox)
  target_compile_definitions(test_model_commands PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()
