# bench_planning: the planners (any the registry finds, e.g. birrt, rrt, ompl:RRTConnect) on the 50
# Panda shelf queries of ../shared/bench/planning, beside OMPL's RRTConnect on raw FCL (no Simox
# layer). Without OMPL or FCL the baseline is skipped with a message; the program still builds.
add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE Simox::VirtualRobot)
target_compile_definitions(bench_planning PRIVATE SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}")
simox_project_target(bench_planning)
include(SimoxOmpl)
simox_find_ompl()
find_package(fcl 0.7 CONFIG QUIET)
if(TARGET simox::ompl AND TARGET fcl)
  target_link_libraries(bench_planning PRIVATE simox::ompl fcl)
  target_compile_definitions(bench_planning PRIVATE SIMOX_BENCH_OMPL_FCL=1)
else()
  message(STATUS "bench_planning: no OMPL+FCL baseline (needs libompl-dev and libfcl-dev)")
endif()
if(TARGET simox-planner-ompl)
  add_dependencies(bench_planning simox-planner-ompl)
endif()
