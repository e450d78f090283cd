# An out-of-tree planner plugin: RRT-Connect over simox::planning::Planner.
cmake_minimum_required(VERSION 3.22)
project(SimoxExamplePlannerRrt LANGUAGES CXX)
if(NOT COMMAND simox_add_plugin)
  find_package(Simox 3 REQUIRED)
endif()
simox_add_plugin(NAME rrt-connect KIND planner SOURCES rrt_connect.cpp)
