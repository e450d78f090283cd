# Physics simulation: the engine-neutral world description, the world every engine runs under
# (checks, joint readback, position control) and the scene-to-world conversion (mm -> m).
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/world_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/physics_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_world.cpp
  ${CMAKE_CURRENT_LIST_DIR}/select_engine.cpp)
