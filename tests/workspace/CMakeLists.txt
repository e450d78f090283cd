# The workspace engine (simox/workspace): maps, fills, queries, base placement, files.
simox_add_test(test_workspace ENGINE_ONLY SOURCES test_workspace.cpp test_workspace_file.cpp)
