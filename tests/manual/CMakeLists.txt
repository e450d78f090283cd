# The manual's API as a test program (spec/manual-api.md): one test per row group, written the way
# the manual's snippets read, on the project's data/, tests/data and ../shared/data/simox.
find_package(nlohmann_json 3 REQUIRED)
simox_add_test(test_manual_models SOURCES test_manual_robot.cpp test_manual_objects.cpp
  LIBS nlohmann_json::nlohmann_json)
