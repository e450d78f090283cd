# Geometry: primitives, hulls, boxes, mass properties and the built-in mesh loaders.
simox_add_test(test_geometry ENGINE_ONLY SOURCES
  test_builtin_loaders.cpp
  test_convex_hull.cpp
  test_mass_properties.cpp
  test_mesh_operations.cpp
  test_mesh_post_processing.cpp
  test_primitives.cpp)

# Plugins linked directly as ordinary libraries (and also loaded through the registry).
if(TARGET simox-mesh-loader-coin)
  simox_add_test(test_coin_mesh_loader SOURCES test_coin_loader.cpp LIBS simox-mesh-loader-coin)
endif()
if(TARGET simox-mesh-loader-assimp)
  simox_add_test(test_assimp_mesh_loader SOURCES test_assimp_loader.cpp LIBS simox-mesh-loader-assimp)
endif()
if(TARGET simox-mesh-loader-coin AND TARGET simox-mesh-loader-assimp)
  simox_add_test(test_shared_meshes SOURCES test_shared_meshes.cpp
    LIBS simox-mesh-loader-coin simox-mesh-loader-assimp)
endif()
