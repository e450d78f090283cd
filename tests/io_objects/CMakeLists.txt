simox_add_test(test_object_io SOURCES test_object_io.cpp)
