# simox_add_plugin(NAME <name> KIND <kind> SOURCES <file>... [LIBS <target>...]
#                  [TARGET <target>] [MODULE] [NO_INSTALL]
#                  [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>])
#
# Builds a Simox plugin: a shared library with hidden visibility that links Simox::core and
# exports only the descriptor that SIMOX_PLUGIN(...) declares in one of its sources. NAME and KIND
# must equal the name and the interface kind given to SIMOX_PLUGIN (checked at compile time).
#
# The same function serves the Simox build tree (plugins/<dir>/CMakeLists.txt) and third-party
# projects after find_package(Simox):
#   - in the Simox tree the library goes to SIMOX_BUILD_PLUGIN_DIR, installs to lib/simox/plugins
#     and is exported as Simox::<kind>-<name>, so programs can also link it directly;
#   - elsewhere it goes to <build>/lib/simox/plugins (point SIMOX_PLUGIN_PATH there) and installs
#     to <prefix>/lib/simox/plugins of that project.
# MODULE makes a library that can only be loaded, not linked (test plugins); NO_INSTALL skips
# the install rule.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(simox_add_plugin)
  cmake_parse_arguments(ARG "MODULE;NO_INSTALL" "NAME;KIND;TARGET;OUTPUT_DIRECTORY;INSTALL_DESTINATION"
    "SOURCES;LIBS" ${ARGN})
  foreach(required NAME KIND SOURCES)
    if(NOT ARG_${required})
      message(FATAL_ERROR "simox_add_plugin: ${required} is required")
    endif()
  endforeach()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "simox_add_plugin: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()

  set(target ${ARG_TARGET})
  if(NOT target)
    set(target simox-${ARG_KIND}-${ARG_NAME})
  endif()
  set(in_simox_tree FALSE)
  if(TARGET simox-core)
    get_target_property(core_imported simox-core IMPORTED)
    if(NOT core_imported)
      set(in_simox_tree TRUE)
    endif()
  endif()

  set(library_type SHARED)
  if(ARG_MODULE)
    set(library_type MODULE)
  endif()
  add_library(${target} ${library_type} ${ARG_SOURCES})
  target_link_libraries(${target} PUBLIC Simox::core ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE
    SIMOX_PLUGIN_EXPECTED_NAME="${ARG_NAME}" SIMOX_PLUGIN_EXPECTED_KIND="${ARG_KIND}")

  if(ARG_OUTPUT_DIRECTORY)
    set(output_directory ${ARG_OUTPUT_DIRECTORY})
  elseif(in_simox_tree)
    set(output_directory ${SIMOX_BUILD_PLUGIN_DIR})
  else()
    set(output_directory ${CMAKE_BINARY_DIR}/lib/simox/plugins)
  endif()
  set_target_properties(${target} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    OUTPUT_NAME ${target}
    LIBRARY_OUTPUT_DIRECTORY ${output_directory}
    EXPORT_NAME ${ARG_KIND}-${ARG_NAME})
  if(NOT CMAKE_CXX_STANDARD)
    target_compile_features(${target} PRIVATE cxx_std_17)
  endif()

  if(in_simox_tree)
    simox_project_target(${target})
    # lib/simox/plugins -> lib, where libsimox-core is.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  else()
    set_target_properties(${target} PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
  endif()

  # The project's own plugins (plugins/CMakeLists.txt sets SIMOX_RECORD_PLUGINS) are listed as
  # KIND/NAME, so that tests know which plugins the build includes (tests/support/skip_policy.hpp).
  if(SIMOX_RECORD_PLUGINS)
    set_property(GLOBAL APPEND PROPERTY SIMOX_BUILT_PLUGINS "${ARG_KIND}/${ARG_NAME}")
    set_property(GLOBAL APPEND PROPERTY SIMOX_BUILT_PLUGIN_TARGETS ${target})
  endif()

  if(NOT ARG_NO_INSTALL)
    set(destination ${ARG_INSTALL_DESTINATION})
    if(NOT destination)
      set(destination ${CMAKE_INSTALL_LIBDIR}/simox/plugins)
    endif()
    if(in_simox_tree AND NOT ARG_MODULE)
      install(TARGETS ${target} EXPORT SimoxTargets LIBRARY DESTINATION ${destination})
    else()
      install(TARGETS ${target} LIBRARY DESTINATION ${destination})
    endif()
  endif()
endfunction()
