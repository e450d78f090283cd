# The `ode` physics plugin: Open Dynamics Engine (Debian libode-dev, double precision).
option(SIMOX_PLUGIN_ODE "Build the ode physics plugin (Open Dynamics Engine)" ON)
if(NOT SIMOX_PLUGIN_ODE)
  return()
endif()
find_path(SIMOX_ODE_INCLUDE_DIR ode/ode.h)
find_library(SIMOX_ODE_LIBRARY NAMES ode)
if(NOT SIMOX_ODE_INCLUDE_DIR OR NOT SIMOX_ODE_LIBRARY)
  message(STATUS "Plugin ode (physics): skipped, ODE not found (install libode-dev)")
  return()
endif()
simox_add_plugin(NAME ode KIND physics TARGET simox-physics-ode
  SOURCES src/ode_physics.cpp
  LIBS ${SIMOX_ODE_LIBRARY})
target_include_directories(simox-physics-ode SYSTEM PRIVATE ${SIMOX_ODE_INCLUDE_DIR})
# Debian's libode is the double-precision build (ode/precision.h defines dDOUBLE).
message(STATUS "Plugin ode (physics): enabled (${SIMOX_ODE_LIBRARY})")
