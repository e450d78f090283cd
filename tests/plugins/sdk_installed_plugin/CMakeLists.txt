# The SDK's template plugin built as a third party builds it, installed into Simox's own plugin
# folder through the documented variable (docs/plugins.md), so that no SIMOX_PLUGIN_PATH is
# needed. Used by tests/plugins/sdk_out_of_tree.cmake (with DESTDIR, as a packager installs).
cmake_minimum_required(VERSION 3.22)
project(SimoxSdkInstalledPlugin LANGUAGES CXX)
find_package(Simox 3 REQUIRED)
simox_add_plugin(NAME my-planner KIND planner SOURCES ${SIMOX_TEMPLATE_DIR}/my_plugin.cpp
  INSTALL_DESTINATION ${SIMOX_PLUGIN_INSTALL_DIR})
# What find_package(Simox) said, for the test to compare with the install prefix.
file(WRITE ${CMAKE_BINARY_DIR}/simox_paths.cmake
  "set(found_plugin_install_dir \"${SIMOX_PLUGIN_INSTALL_DIR}\")\nset(found_include_dir \"${SIMOX_INCLUDE_DIR}\")\n")
