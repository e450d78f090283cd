# Kinematics: analytic Jacobians, pseudo-inverses, differential IK over (model, data).
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/jacobian.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pseudo_inverse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/differential_ik.cpp)
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ik_chain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/jacobian_ik_solver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/make_ik_problem.cpp)
