simox_add_test(test_kinematics SOURCES test_jacobian.cpp test_ik.cpp test_hierarchical_ik.cpp test_joint_limits.cpp
               test_argument_checks.cpp test_differential_ik_search.cpp test_multi_dof_joints.cpp)
if(TARGET simox-ik-solver-lm)
  target_link_libraries(test_kinematics PRIVATE simox-ik-solver-lm)
  target_compile_definitions(test_kinematics PRIVATE SIMOX_HAVE_IK_LM=1)
endif()
# `simox ik` as a user runs it (needs the tool and nlohmann_json).
find_package(nlohmann_json 3 QUIET)
if(TARGET simox AND nlohmann_json_FOUND)
  simox_add_test(test_simox_ik_command SOURCES test_simox_ik_command.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_simox_ik_command simox)
  target_compile_definitions(test_simox_ik_command PRIVATE SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()
