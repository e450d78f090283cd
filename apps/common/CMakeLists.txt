# What the `simox` tool and `simox-viewer` share: the command line's common options and errors,
# option values (--set, --mode, sizes; every numeric option through numeric_option.hpp), the
# detection of a Simox file's kind, and a scene made ready for planning (`simox plan`,
# `simox demo`, the viewer's planning panel).
add_library(simox-app-common STATIC command_line.cpp option_values.cpp numeric_option.cpp
  model_files.cpp scene_planning.cpp)
target_include_directories(simox-app-common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simox-app-common PUBLIC Simox::VirtualRobot)
simox_project_target(simox-app-common)
