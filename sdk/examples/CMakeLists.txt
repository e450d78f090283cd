# Both SDK examples in one build. Each folder also builds on its own.
cmake_minimum_required(VERSION 3.22)
project(SimoxSdkExamples LANGUAGES CXX)
find_package(Simox 3 REQUIRED)
add_subdirectory(planner_rrt)
add_subdirectory(collision_spheres)
