# Collision: the interface's built-in `pqp` backend, exact triangle queries, the broadphase and
# the brute-force reference.
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/triangle_tests.cpp
  ${CMAKE_CURRENT_LIST_DIR}/obb_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rss_distance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pqp_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/brute_force.cpp
  ${CMAKE_CURRENT_LIST_DIR}/broadphase.cpp)
