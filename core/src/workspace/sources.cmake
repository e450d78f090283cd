# Workspace analysis: reachability and manipulability maps as data, filled by free functions
# over (model, data) on all cores, their queries, base placement, and Simox's binary files
# (bzip2-compressed data through libbz2), and their drawing into a DrawList
# (simox/visualization/workspace_drawing.hpp).
find_package(BZip2 REQUIRED)
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/workspace_map.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_fill.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_queries.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_grid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/manipulability.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_drawing.cpp)
target_link_libraries(simox-core PRIVATE BZip2::BZip2)
