# The `fcl` collision plugin: FCL 0.7 (Debian libfcl-dev), OBBRSS trees and native primitives.
option(SIMOX_PLUGIN_FCL "Build the fcl collision plugin (FCL 0.7)" ON)
if(NOT SIMOX_PLUGIN_FCL)
  return()
endif()
find_package(fcl 0.7 CONFIG QUIET)
if(NOT TARGET fcl)
  message(STATUS "Plugin fcl (collision): skipped, FCL 0.7 not found (install libfcl-dev)")
  return()
endif()

simox_add_plugin(NAME fcl KIND collision TARGET simox-collision-fcl
  SOURCES src/fcl_backend.cpp
  LIBS fcl)
message(STATUS "Plugin fcl (collision): enabled (FCL ${fcl_VERSION})")
