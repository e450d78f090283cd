# The manual's API as a test program (spec/manual-api.md): one test per row group, written the way
# the manual's snippets read, on the project's data/, tests/data and ../shared/data/simox.
find_package(nlohmann_json 3 REQUIRED)
simox_add_test(test_manual_models SOURCES test_manual_robot.cpp test_manual_objects.cpp
  LIBS nlohmann_json::nlohmann_json)
# Chapter 5 (GraspStudio): planning, storing and replaying grasps on the shared objects.
simox_add_test(test_manual_grasping SOURCES test_manual_grasping.cpp LIBS nlohmann_json::nlohmann_json)
if(TARGET simox-mesh-loader-coin)
  add_dependencies(test_manual_grasping simox-mesh-loader-coin)
endif()
# Chapter 4 (Saba): BiRrt around an obstacle, IK-RRT to a grasp, shortcutting, on ArmarIII.
simox_add_test(test_manual_planning SOURCES test_manual_planning.cpp LIBS nlohmann_json::nlohmann_json)
if(TARGET simox-mesh-loader-coin)
  add_dependencies(test_manual_planning simox-mesh-loader-coin)
endif()
# Chapter 3.2.6 (workspace analysis): reachability and manipulability maps, base placement.
simox_add_test(test_manual_workspace SOURCES test_manual_workspace.cpp LIBS nlohmann_json::nlohmann_json)
