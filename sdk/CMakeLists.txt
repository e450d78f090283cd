# The SDK: the CMake package third parties build plugins and programs against.
#   find_package(Simox 3 REQUIRED)  ->  Simox::core, Simox::<kind>-<name> per in-tree plugin,
#                                       simox_add_plugin(), SIMOX_PLUGIN_INSTALL_DIR
include(CMakePackageConfigHelpers)

set(SIMOX_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Simox)

install(EXPORT SimoxTargets NAMESPACE Simox:: FILE SimoxTargets.cmake DESTINATION ${SIMOX_CMAKE_INSTALL_DIR})

configure_package_config_file(SimoxConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/SimoxConfig.cmake
  INSTALL_DESTINATION ${SIMOX_CMAKE_INSTALL_DIR}
  PATH_VARS SIMOX_INSTALL_PLUGIN_DIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SimoxConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)

install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/SimoxConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SimoxConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/SimoxPlugin.cmake
  DESTINATION ${SIMOX_CMAKE_INSTALL_DIR})

# The template and the examples, as starting points for plugin authors.
install(DIRECTORY template examples DESTINATION ${CMAKE_INSTALL_DATADIR}/simox/sdk)
