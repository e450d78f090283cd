# libsimox-core: the model, the math, the file formats, the interfaces, the plugin registry.
# Each module lists its own sources in a sources.cmake beside them (core/src/<module>/..., at
# any depth), so that modules can grow without touching this file.
add_library(simox-core SHARED)
add_library(Simox::core ALIAS simox-core)
set_target_properties(simox-core PROPERTIES OUTPUT_NAME simox-core VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME core)

include(GenerateExportHeader)
generate_export_header(simox-core BASE_NAME SIMOX_CORE
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/simox/core/export.hpp)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/simox/core/version.hpp @ONLY)

target_include_directories(simox-core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(simox-core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(simox-core PRIVATE
  SIMOX_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${SIMOX_INSTALL_PLUGIN_DIR}"
  SIMOX_BUILD_PLUGIN_DIR="${SIMOX_BUILD_PLUGIN_DIR}")
simox_project_target(simox-core)

file(GLOB_RECURSE SIMOX_CORE_SOURCE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/sources.cmake)
list(SORT SIMOX_CORE_SOURCE_LISTS)
foreach(list_file ${SIMOX_CORE_SOURCE_LISTS})
  include(${list_file})
endforeach()

install(TARGETS simox-core EXPORT SimoxTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
