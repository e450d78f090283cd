# An out-of-tree collision backend: exact brute-force triangle tests, culled by bounding spheres.
cmake_minimum_required(VERSION 3.22)
project(SimoxExampleCollisionSpheres LANGUAGES CXX)
if(NOT COMMAND simox_add_plugin)
  find_package(Simox 3 REQUIRED)
endif()
simox_add_plugin(NAME spheres KIND collision SOURCES sphere_culled_backend.cpp triangle_queries.cpp)
