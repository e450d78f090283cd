# A new Simox plugin. Copy this folder, rename, then:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<simox prefix> && cmake --build build
#   SIMOX_PLUGIN_PATH=$PWD/build/lib/simox/plugins simox plugins
cmake_minimum_required(VERSION 3.22)
project(MySimoxPlugin LANGUAGES CXX)

find_package(Simox 3 REQUIRED)

# NAME: what configs select ([<kind>] backend = "<NAME>"); it must equal the name in
# SIMOX_PLUGIN(...). KIND: the interface's kPluginKind: collision, mesh-loader, visualization,
# ik-solver, planner or grasp-quality. LIBS: the libraries your implementation wraps.
simox_add_plugin(NAME my-planner KIND planner SOURCES my_plugin.cpp)

# Installs to <prefix>/lib/simox/plugins. To install into Simox's own plugin folder instead,
# so that no SIMOX_PLUGIN_PATH is needed, pass INSTALL_DESTINATION ${SIMOX_PLUGIN_INSTALL_DIR}.
