simox_add_test(test_scene_io SOURCES test_scene_io.cpp)
