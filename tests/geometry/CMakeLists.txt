# Geometry: primitives, hulls, boxes, mass properties and the built-in mesh loaders.
simox_add_test(test_geometry SOURCES
  test_builtin_loaders.cpp
  test_convex_hull.cpp
  test_mass_properties.cpp
  test_mesh_operations.cpp
  test_primitives.cpp)
