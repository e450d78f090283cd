# Collision: the interface's built-in `pqp` backend, exact triangle queries, the broadphase and
# the brute-force reference; the collision world (robot + scene queried with a RobotData) and its
# allowed-collision matrix.
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/triangle_tests.cpp
  ${CMAKE_CURRENT_LIST_DIR}/obb_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rss_distance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pqp_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/brute_force.cpp
  ${CMAKE_CURRENT_LIST_DIR}/broadphase.cpp
  ${CMAKE_CURRENT_LIST_DIR}/allowed_collision_matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_pair_rules.cpp
  ${CMAKE_CURRENT_LIST_DIR}/collision_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/world_queries.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sample_allowed_pairs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plane_contacts.cpp)
