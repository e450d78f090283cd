# A program built against an installed Simox, as a third party would: it runs one query through
# each backend the config file selects. Used by tests/plugins/sdk_out_of_tree.cmake.
cmake_minimum_required(VERSION 3.22)
project(SimoxSdkConsumer LANGUAGES CXX)
find_package(Simox 3 REQUIRED)
add_executable(sdk_query sdk_query.cpp)
target_link_libraries(sdk_query PRIVATE Simox::core)
