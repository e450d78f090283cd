# The SDK as a third party uses it: install Simox into a fresh prefix, build sdk/examples and a
# small program against it with plain CMake, select the example plugins in a config file and
# run a query through each.
#   cmake -DSIMOX_SOURCE_DIR=... -DSIMOX_BINARY_DIR=... -DWORK_DIR=... [-DGENERATOR=Ninja] [-DSANITIZE=ON] -P sdk_out_of_tree.cmake
foreach(variable SIMOX_SOURCE_DIR SIMOX_BINARY_DIR WORK_DIR)
  if(NOT ${variable})
    message(FATAL_ERROR "${variable} is required")
  endif()
endforeach()
if(NOT GENERATOR)
  set(GENERATOR "Ninja")
endif()

function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE status
    OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${output}")
  endif()
  set(run_output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/xdg)
set(prefix ${WORK_DIR}/prefix)

# Like every CTest test, this one expects a built tree: install fails if an installed target is
# missing.
run(${CMAKE_COMMAND} --install ${SIMOX_BINARY_DIR} --prefix ${prefix})
foreach(installed bin/simox lib/cmake/Simox/SimoxConfig.cmake lib/cmake/Simox/SimoxPlugin.cmake
    include/simox/plugin/plugin_descriptor.hpp include/simox/core/export.hpp)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install lacks ${installed}")
  endif()
endforeach()

set(configure_options -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
if(SANITIZE)
  # Consumers of a sanitized Simox must load the sanitizer runtime first: build them with it too.
  list(APPEND configure_options "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
       "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
       "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
run(${CMAKE_COMMAND} -S ${SIMOX_SOURCE_DIR}/sdk/examples -B ${WORK_DIR}/examples ${configure_options})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/examples -j2)
run(${CMAKE_COMMAND} -S ${SIMOX_SOURCE_DIR}/tests/plugins/sdk_consumer -B ${WORK_DIR}/consumer ${configure_options})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer -j2)

file(WRITE ${WORK_DIR}/config/select-examples.toml [=[
[collision]
backend = "spheres"

[planner]
backend = "rrt-connect"

[planner.rrt-connect]
step_size = 0.75
seed = 7
]=])
set(ENV{SIMOX_PLUGIN_PATH} ${WORK_DIR}/examples/lib/simox/plugins)
set(ENV{SIMOX_CONFIG} ${WORK_DIR}/config/select-examples.toml)
set(ENV{XDG_CONFIG_HOME} ${WORK_DIR}/xdg)

run(${prefix}/bin/simox plugins --json)
set(listing "${run_output}")
foreach(expected spheres rrt-connect)
  string(JSON count LENGTH "${listing}" plugins)
  math(EXPR last "${count} - 1")
  set(found FALSE)
  foreach(i RANGE ${last})
    string(JSON name ERROR_VARIABLE ignored GET "${listing}" plugins ${i} name)
    string(JSON status GET "${listing}" plugins ${i} status)
    if(name STREQUAL expected AND status STREQUAL "loaded")
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "simox plugins does not list ${expected} as loaded:\n${listing}")
  endif()
endforeach()
string(JSON selected_collision GET "${listing}" selected collision)
string(JSON selected_planner GET "${listing}" selected planner)
if(NOT selected_collision STREQUAL "spheres" OR NOT selected_planner STREQUAL "rrt-connect")
  message(FATAL_ERROR "wrong selection: collision=${selected_collision} planner=${selected_planner}")
endif()
# The installed core finds the install's own plugin folder, wherever the prefix is.
string(JSON search_paths GET "${listing}" search_paths)
string(FIND "${search_paths}" "${prefix}/lib/simox/plugins" install_path_index)
if(install_path_index LESS 0)
  message(FATAL_ERROR "the install's plugin folder is not searched: ${search_paths}")
endif()

run(${WORK_DIR}/consumer/sdk_query)
message(STATUS "${run_output}")
