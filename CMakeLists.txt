cmake_minimum_required(VERSION 3.22)
project(Simox VERSION 3.0.0 DESCRIPTION "Robot models, kinematics, collision, planning and grasping" LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SimoxWarnings)
include(SimoxPlugin)

option(SIMOX_WERROR "Treat warnings in the project's own code as errors" ON)
option(SIMOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SIMOX_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(SIMOX_BUILD_TESTS "Build the test suite" ON)
option(SIMOX_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(SIMOX_BUILD_APPS "Build the simox command line tool" ON)

if(SIMOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC's -Wmaybe-uninitialized is unreliable under -fsanitize=address (GCC's manual says so):
  # with -O1 it reports libstdc++'s own std::regex/std::function internals. Other builds keep it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # Known third-party findings, suppressed by hooks compiled into each executable.
  set(SIMOX_SANITIZER_DEFAULTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizers/sanitizer_defaults.cpp)
  add_compile_definitions(SIMOX_ASAN_SUPPRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizers/asan.supp")
endif()

if(SIMOX_SANITIZE_THREAD)
  if(SIMOX_SANITIZE)
    message(FATAL_ERROR "SIMOX_SANITIZE_THREAD and SIMOX_SANITIZE exclude each other (ThreadSanitizer cannot run with AddressSanitizer)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Where the build tree collects runtime-loadable plugins, and where an install puts them.
set(SIMOX_BUILD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/simox/plugins)
set(SIMOX_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/simox/plugins)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The shared data set (robots, objects, benchmark problems) lives beside the repository.
set(SIMOX_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder (../shared)")
set(SIMOX_PROJECT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(plugins)
if(SIMOX_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SIMOX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIMOX_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
add_subdirectory(sdk)
