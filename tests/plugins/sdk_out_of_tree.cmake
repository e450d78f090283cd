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

# Like run(), but expecting exit status 2 (bad input) and returning stderr in run_error.
function(run_refused)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE status
    OUTPUT_VARIABLE output ERROR_VARIABLE error)
  if(NOT status EQUAL 2)
    message(FATAL_ERROR "expected exit status 2, got ${status}: ${ARGN}\n${output}${error}")
  endif()
  set(run_error "${error}" PARENT_SCOPE)
endfunction()
function(expect_in text expected what)
  string(FIND "${text}" "${expected}" index)
  if(index LESS 0)
    message(FATAL_ERROR "${what}: expected to find\n  ${expected}\ngot\n${text}")
  endif()
endfunction()

# The installed demo reads the installed data (PREFIX/share/simox), not the source tree's.
if(NOT EXISTS ${prefix}/share/simox/scenes/demo_scene.xml)
  message(FATAL_ERROR "the install lacks share/simox/scenes/demo_scene.xml")
endif()
run(${prefix}/bin/simox demo)
expect_in("${run_output}" "from ${prefix}/share/simox/scenes/demo_scene.xml" "simox demo")

# A plugin installed as docs/plugins.md says: INSTALL_DESTINATION ${SIMOX_PLUGIN_INSTALL_DIR},
# with DESTDIR as a packager does. Its files land under DESTDIR + the Simox prefix (not the
# system prefix), and once in place Simox finds it without SIMOX_PLUGIN_PATH.
run(${CMAKE_COMMAND} -S ${SIMOX_SOURCE_DIR}/tests/plugins/sdk_installed_plugin
  -B ${WORK_DIR}/installed-plugin ${configure_options}
  -DSIMOX_TEMPLATE_DIR=${prefix}/share/simox/sdk/template)
include(${WORK_DIR}/installed-plugin/simox_paths.cmake)
if(NOT found_plugin_install_dir STREQUAL "${prefix}/lib/simox/plugins" OR
   NOT found_include_dir STREQUAL "${prefix}/include")
  message(FATAL_ERROR "SimoxConfig.cmake points outside its prefix ${prefix}: "
    "SIMOX_PLUGIN_INSTALL_DIR=${found_plugin_install_dir} SIMOX_INCLUDE_DIR=${found_include_dir}")
endif()
run(${CMAKE_COMMAND} --build ${WORK_DIR}/installed-plugin -j2)
set(ENV{DESTDIR} ${WORK_DIR}/stage)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/installed-plugin)
unset(ENV{DESTDIR})
set(staged ${WORK_DIR}/stage${prefix}/lib/simox/plugins/libsimox-planner-my-planner.so)
if(NOT EXISTS ${staged})
  file(GLOB_RECURSE staged_files LIST_DIRECTORIES false ${WORK_DIR}/stage/*)
  message(FATAL_ERROR "DESTDIR install did not put the plugin at ${staged}; it installed: ${staged_files}")
endif()
# The package unpacked at its destination.
file(COPY ${staged} DESTINATION ${prefix}/lib/simox/plugins)

unset(ENV{SIMOX_PLUGIN_PATH})
file(WRITE ${WORK_DIR}/config/select-installed.toml [=[
[planner]
backend = "my-planner"

[planner.my-planner]
my_option = 2.5
]=])
set(ENV{SIMOX_CONFIG} ${WORK_DIR}/config/select-installed.toml)
run(${prefix}/bin/simox plugins --json)
string(JSON selected_planner GET "${run_output}" selected planner)
expect_in("${run_output}" "${prefix}/lib/simox/plugins/libsimox-planner-my-planner.so" "simox plugins")
if(NOT selected_planner STREQUAL "my-planner")
  message(FATAL_ERROR "the installed plugin is not selected: ${selected_planner}")
endif()
# simox config lists the plugin's parameter with its value and origin.
run(${prefix}/bin/simox config)
expect_in("${run_output}" "[planner.my-planner]" "simox config")
expect_in("${run_output}" "my_option = 2.5" "simox config")
expect_in("${run_output}" "# ${WORK_DIR}/config/select-installed.toml:5: what it changes" "simox config")
expect_in("${run_output}" "max_iterations = 0" "simox config (the jacobian solver's parameters)")

# An unknown or wrongly typed plugin parameter is bad input: exit 2, FILE:LINE, plugin, key.
file(WRITE ${WORK_DIR}/config/unknown-key.toml "[planner.my-planner]\nmy_opton = 2.5\n")
set(ENV{SIMOX_CONFIG} ${WORK_DIR}/config/unknown-key.toml)
run_refused(${prefix}/bin/simox config)
expect_in("${run_error}" "${WORK_DIR}/config/unknown-key.toml:2: planner 'my-planner' has no parameter 'my_opton'; it has: my_option" "simox config, unknown key")
file(WRITE ${WORK_DIR}/config/wrong-type.toml "[planner.my-planner]\nmy_option = \"big\"\n")
set(ENV{SIMOX_CONFIG} ${WORK_DIR}/config/wrong-type.toml)
run_refused(${prefix}/bin/simox config)
expect_in("${run_error}" "${WORK_DIR}/config/wrong-type.toml:2: planner 'my-planner' parameter 'my_option': expected a float, got string \"big\"" "simox config, wrong type")

# Selecting a plugin that was refused names the refused file and why.
file(MAKE_DIRECTORY ${WORK_DIR}/broken-plugins)
file(WRITE ${WORK_DIR}/broken-plugins/libsimox-collision-ghost.so "not a library\n")
set(ENV{SIMOX_PLUGIN_PATH} ${WORK_DIR}/broken-plugins)
file(WRITE ${WORK_DIR}/config/select-refused.toml "[collision]\nbackend = \"ghost\"\n")
set(ENV{SIMOX_CONFIG} ${WORK_DIR}/config/select-refused.toml)
run_refused(${prefix}/bin/simox config)
expect_in("${run_error}" "select-refused.toml:2: unknown collision backend \"ghost\"" "selecting a refused plugin")
expect_in("${run_error}" "${WORK_DIR}/broken-plugins/libsimox-collision-ghost.so (by its file name, maybe that plugin) was refused: not a loadable library" "selecting a refused plugin")
