# The plugin registry, configuration and discovery. Boost.DLL is header-only but needs
# Boost.Filesystem; toml++ stays private to the core (no TOML type appears in a public header).
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(tomlplusplus 3 REQUIRED)
target_sources(simox-core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plugin_registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_discovery.cpp
  ${CMAKE_CURRENT_LIST_DIR}/builtin_plugins.cpp
  ${CMAKE_CURRENT_LIST_DIR}/config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_options.cpp
  ${CMAKE_CURRENT_LIST_DIR}/library_pinning.cpp)
target_link_libraries(simox-core PUBLIC Boost::headers PRIVATE Boost::filesystem tomlplusplus::tomlplusplus)
target_compile_definitions(simox-core PRIVATE SIMOX_BUILD_LIBRARY_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
# Consumers of the installed package need C++17 for the public headers.
target_compile_features(simox-core PUBLIC cxx_std_17)
