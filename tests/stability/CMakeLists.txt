simox_add_test(test_stability SOURCES test_stability.cpp)
