# Plugin registry, configuration, the simox plugins/config commands and the SDK.

# Deliberately good and broken plugins, in a folder of their own so no other test loads them.
set(SIMOX_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixture-plugins)
set(fixture_targets)
# fixture file:plugin name, as its SIMOX_PLUGIN line says.
foreach(entry greeter_hello:hello greeter_hello_again:hello throwing_factory:unlicensed throwing_non_std:odd)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 fixture)
  list(GET entry 1 plugin_name)
  simox_add_plugin(NAME ${plugin_name} KIND test-greeter TARGET simox-test-${fixture} MODULE NO_INSTALL
    SOURCES fixtures/${fixture}.cpp OUTPUT_DIRECTORY ${SIMOX_TEST_PLUGIN_DIR})
  set_target_properties(simox-test-${fixture} PROPERTIES PREFIX "" OUTPUT_NAME ${fixture})
  list(APPEND fixture_targets simox-test-${fixture})
endforeach()
# These do not use SIMOX_PLUGIN (or are no plugins at all), so they are plain modules.
foreach(fixture wrong_abi wrong_core_major no_descriptor undefined_symbol)
  add_library(simox-test-${fixture} MODULE fixtures/${fixture}.cpp)
  target_link_libraries(simox-test-${fixture} PRIVATE Simox::core)
  set_target_properties(simox-test-${fixture} PROPERTIES PREFIX "" OUTPUT_NAME ${fixture}
    LIBRARY_OUTPUT_DIRECTORY ${SIMOX_TEST_PLUGIN_DIR} CXX_VISIBILITY_PRESET hidden)
  simox_project_target(simox-test-${fixture})
  list(APPEND fixture_targets simox-test-${fixture})
endforeach()
# A text file that only looks like a library.
file(MAKE_DIRECTORY ${SIMOX_TEST_PLUGIN_DIR})
file(WRITE ${SIMOX_TEST_PLUGIN_DIR}/not_a_library.so "This is a text file, not a shared library.\n")
add_custom_target(simox-test-plugin-fixtures DEPENDS ${fixture_targets})

simox_add_test(test_plugin_registry ENGINE_ONLY SOURCES test_plugin_registry.cpp test_plugin_interfaces.cpp)
simox_add_test(test_plugin_config SOURCES test_plugin_config.cpp)
# Declared parameters and [KIND.NAME] tables reaching the plugins (the real ones when built).
simox_add_test(test_plugin_options SOURCES test_plugin_options.cpp)
foreach(plugin_target simox-ik-solver-lm simox-collision-fcl simox-collision-bullet)
  if(TARGET ${plugin_target})
    add_dependencies(test_plugin_options ${plugin_target})
  endif()
endforeach()
foreach(test test_plugin_registry test_plugin_config)
  add_dependencies(${test} simox-test-plugin-fixtures)
  target_compile_definitions(${test} PRIVATE SIMOX_TEST_PLUGIN_DIR="${SIMOX_TEST_PLUGIN_DIR}")
  target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
  target_link_libraries(${test} PRIVATE ${CMAKE_DL_LIBS})
endforeach()

if(TARGET simox)
  find_package(nlohmann_json 3 REQUIRED)
  simox_add_test(test_simox_tool SOURCES test_simox_tool.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_simox_tool simox simox-test-plugin-fixtures)
  target_compile_definitions(test_simox_tool PRIVATE SIMOX_TEST_PLUGIN_DIR="${SIMOX_TEST_PLUGIN_DIR}"
    SIMOX_TOOL="$<TARGET_FILE:simox>")
endif()

# The out-of-tree SDK build (installs into a temporary prefix; needs a complete build).
add_test(NAME sdk_out_of_tree COMMAND ${CMAKE_COMMAND}
  -DSIMOX_SOURCE_DIR=${CMAKE_SOURCE_DIR} -DSIMOX_BINARY_DIR=${CMAKE_BINARY_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk-out-of-tree -DGENERATOR=${CMAKE_GENERATOR}
  -DSANITIZE=${SIMOX_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_out_of_tree.cmake)
set_tests_properties(sdk_out_of_tree PROPERTIES TIMEOUT 600 LABELS sdk RUN_SERIAL TRUE)

# Every plugin this build includes loads (tests/support/skip_policy.hpp); they are built first.
simox_add_test(test_built_plugins ENGINE_ONLY SOURCES test_built_plugins.cpp)
get_property(simox_built_plugin_targets GLOBAL PROPERTY SIMOX_BUILT_PLUGIN_TARGETS)
if(simox_built_plugin_targets)
  add_dependencies(test_built_plugins ${simox_built_plugin_targets})
endif()
