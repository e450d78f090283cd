# Tests: unit/ (one file per concept), compat/ (against ../shared/data), manual/ (the manual's
# snippets), integration/. Every folder registers its tests with simox_add_test().
find_package(GTest REQUIRED)
include(GoogleTest)

# simox_add_test(NAME SOURCES ... [LIBS ...] [ENGINE_ONLY]): one GoogleTest executable, its tests
# discovered by CTest. It links the manual's facade (Simox::VirtualRobot) unless ENGINE_ONLY, which
# links the engine alone: the facade's headers are then not on its include path.
function(simox_add_test name)
  cmake_parse_arguments(ARG "ENGINE_ONLY" "" "SOURCES;LIBS" ${ARGN})
  # plugins/CMakeLists.txt: the plugins this build includes, the folders whose plugins it does not.
  get_property(built_plugins GLOBAL PROPERTY SIMOX_BUILT_PLUGINS)
  get_property(plugins_not_built GLOBAL PROPERTY SIMOX_PLUGINS_NOT_BUILT)
  string(REPLACE ";" "," built_plugins "${built_plugins}")
  string(REPLACE ";" "," plugins_not_built "${plugins_not_built}")
  add_executable(${name} ${ARG_SOURCES} ${SIMOX_SANITIZER_DEFAULTS})
  if(ARG_ENGINE_ONLY)
    target_link_libraries(${name} PRIVATE Simox::core GTest::gtest GTest::gtest_main ${ARG_LIBS})
  else()
    target_link_libraries(${name} PRIVATE Simox::VirtualRobot GTest::gtest GTest::gtest_main ${ARG_LIBS})
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}"
    SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}"
    SIMOX_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    SIMOX_BINARY_DIR="${CMAKE_BINARY_DIR}"
    SIMOX_BUILT_PLUGINS="${built_plugins}"
    SIMOX_PLUGINS_NOT_BUILT="${plugins_not_built}")
  simox_project_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "SIMOX_PLUGIN_PATH=${SIMOX_BUILD_PLUGIN_DIR}")
endfunction()

file(GLOB SIMOX_TEST_DIRS CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT SIMOX_TEST_DIRS)
foreach(dir ${SIMOX_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
