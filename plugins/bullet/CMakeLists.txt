# The `bullet` collision plugin: Bullet 3 (Debian libbullet-dev), double-precision build.
option(SIMOX_PLUGIN_BULLET "Build the bullet collision plugin (Bullet 3)" ON)
if(NOT SIMOX_PLUGIN_BULLET)
  return()
endif()
# Debian ships single- and double-precision libraries; millimetre distances to 1e-3 mm on
# objects of a few hundred mm want doubles.
find_path(SIMOX_BULLET_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet)
find_library(SIMOX_BULLET_COLLISION_LIBRARY NAMES BulletCollision-float64)
find_library(SIMOX_BULLET_LINEARMATH_LIBRARY NAMES LinearMath-float64)
if(NOT SIMOX_BULLET_INCLUDE_DIR OR NOT SIMOX_BULLET_COLLISION_LIBRARY OR NOT SIMOX_BULLET_LINEARMATH_LIBRARY)
  message(STATUS "Plugin bullet (collision): skipped, Bullet 3 (double precision) not found (install libbullet-dev)")
  return()
endif()

simox_add_plugin(NAME bullet KIND collision TARGET simox-collision-bullet
  SOURCES src/bullet_backend.cpp
  LIBS ${SIMOX_BULLET_COLLISION_LIBRARY} ${SIMOX_BULLET_LINEARMATH_LIBRARY})
target_include_directories(simox-collision-bullet SYSTEM PRIVATE ${SIMOX_BULLET_INCLUDE_DIR})
target_compile_definitions(simox-collision-bullet PRIVATE BT_USE_DOUBLE_PRECISION)
message(STATUS "Plugin bullet (collision): enabled (${SIMOX_BULLET_COLLISION_LIBRARY})")

# The `bullet` physics plugin: its own library (a plugin exports one descriptor, of one kind),
# beside the collision part because both need the same double-precision Bullet.
find_library(SIMOX_BULLET_DYNAMICS_LIBRARY NAMES BulletDynamics-float64)
if(NOT SIMOX_BULLET_DYNAMICS_LIBRARY)
  message(STATUS "Plugin bullet (physics): skipped, BulletDynamics (double precision) not found (install libbullet-dev)")
  return()
endif()
simox_add_plugin(NAME bullet KIND physics TARGET simox-physics-bullet
  SOURCES src/bullet_physics.cpp
  LIBS ${SIMOX_BULLET_DYNAMICS_LIBRARY} ${SIMOX_BULLET_COLLISION_LIBRARY} ${SIMOX_BULLET_LINEARMATH_LIBRARY})
target_include_directories(simox-physics-bullet SYSTEM PRIVATE ${SIMOX_BULLET_INCLUDE_DIR})
target_compile_definitions(simox-physics-bullet PRIVATE BT_USE_DOUBLE_PRECISION)
message(STATUS "Plugin bullet (physics): enabled (${SIMOX_BULLET_DYNAMICS_LIBRARY})")
