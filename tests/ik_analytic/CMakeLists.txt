# Closed-form IK: subproblems, chain extraction, each family, the solver over the bench queries.
if(NOT TARGET simox-ik-solver-analytic)
  return()
endif()
file(GLOB SIMOX_IK_ANALYTIC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
simox_add_test(test_ik_analytic SOURCES ${SIMOX_IK_ANALYTIC_TESTS} LIBS simox-ik-solver-analytic)
