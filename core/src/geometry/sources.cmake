target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/bounding_box.cpp
  ${CMAKE_CURRENT_LIST_DIR}/convex_hull.cpp
  ${CMAKE_CURRENT_LIST_DIR}/load_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mass_properties.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_loader_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_operations.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_post_processing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/obj_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/primitives.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stl_loader.cpp)
