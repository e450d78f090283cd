# The engine stands without the facade. Every engine header compiles against the engine target
# alone (a build failure otherwise), and a file that includes a facade header does not.
file(GLOB_RECURSE SIMOX_ENGINE_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/core/include CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/include/simox/*.hpp)
list(SORT SIMOX_ENGINE_HEADERS)
set(SIMOX_ENGINE_HEADER_INCLUDES "")
foreach(header ${SIMOX_ENGINE_HEADERS})
  string(APPEND SIMOX_ENGINE_HEADER_INCLUDES "#include <${header}>\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/all_engine_headers.cpp
  CONTENT "// Generated: every engine header, compiled with the engine's include path only.\n${SIMOX_ENGINE_HEADER_INCLUDES}")
add_library(simox-engine-headers-alone OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_engine_headers.cpp)
target_link_libraries(simox-engine-headers-alone PRIVATE Simox::core)

# The same compiler and engine include path on a file that includes <VirtualRobot/Robot.h>.
add_test(NAME layers_engine_cannot_include_the_facade
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
          "-I$<JOIN:$<TARGET_PROPERTY:simox-core,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          ${CMAKE_CURRENT_SOURCE_DIR}/includes_the_facade.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(layers_engine_cannot_include_the_facade PROPERTIES
  PASS_REGULAR_EXPRESSION "VirtualRobot/Robot.h: No such file or directory")

# The same for the manual's GraspStudio headers (facade/include/GraspPlanning).
add_test(NAME layers_engine_cannot_include_graspstudio
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only
          "-I$<JOIN:$<TARGET_PROPERTY:simox-core,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          ${CMAKE_CURRENT_SOURCE_DIR}/includes_graspstudio.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(layers_engine_cannot_include_graspstudio PROPERTIES
  PASS_REGULAR_EXPRESSION "GraspPlanning/GraspStudio.h: No such file or directory")
