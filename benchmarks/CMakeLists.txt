# Benchmark programs: Release builds print JSON and a table (see docs/benchmarks.md).
# What the programs share (timing, statistics): benchmarks/support.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
file(GLOB SIMOX_BENCH_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT SIMOX_BENCH_DIRS)
foreach(dir ${SIMOX_BENCH_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
