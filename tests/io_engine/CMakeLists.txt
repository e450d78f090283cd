# The Simox XML readers and writers as an engine module (simox::io): data paths come from the
# load options only. The engine alone (ENGINE_ONLY: the facade's headers are not on the path).
simox_add_test(test_io_engine ENGINE_ONLY SOURCES test_io_data_paths.cpp test_io_round_trip.cpp)
