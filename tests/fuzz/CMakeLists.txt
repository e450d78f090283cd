# Fuzz harnesses (docs/fuzzing.md). Each harness is one LLVMFuzzerTestOneInput in fuzz_NAME.cpp,
# built twice from the same source:
#  - fuzz_replay_NAME, in every build: the harness with replay_main.cpp, a plain main() that feeds
#    it every regression input (tests/fuzz/regressions/NAME/) and the seed corpus. CTest runs it
#    (test fuzz_replay.NAME, a few seconds), so `make test` replays them with gcc and `make asan`
#    under AddressSanitizer/UndefinedBehaviorSanitizer;
#  - fuzz_NAME, in the fuzz preset only (clang, SIMOX_FUZZ): the harness linked with libFuzzer,
#    run by `make fuzz` (scripts/fuzz.sh) for a bounded time.
# The seed corpus is referenced, not copied: the project's data/ and tests/data/, ../shared's
# data and the small generated corpus in tests/fuzz/corpus/NAME/, chosen by extension and by a
# text the file's first 4 KiB contain (replay_main.cpp's --ext/--contains).

set(SIMOX_FUZZ_REPLAY_SECONDS 5 CACHE STRING "Time budget of one fuzz replay test for its seed files (regressions always run in full)")
set(SIMOX_FUZZ_SEED_MAX_BYTES 262144 CACHE STRING "Largest file taken as a fuzz seed")

set(SIMOX_FUZZ_HARNESSES "" CACHE INTERNAL "")

# simox_fuzz_harness(NAME [EXT .a,.b] [CONTAINS TEXT...] SEEDS PATH...)
function(simox_fuzz_harness name)
  cmake_parse_arguments(ARG "" "EXT" "CONTAINS;SEEDS" ${ARGN})
  set(filter --max-bytes ${SIMOX_FUZZ_SEED_MAX_BYTES})
  if(ARG_EXT)
    list(APPEND filter --ext ${ARG_EXT})
  endif()
  foreach(text ${ARG_CONTAINS})
    list(APPEND filter --contains ${text})
  endforeach()
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set(corpus "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()

  add_executable(fuzz_replay_${name} replay_main.cpp fuzz_${name}.cpp ${SIMOX_SANITIZER_DEFAULTS})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${SIMOX_FUZZ_CORE})
  target_compile_definitions(fuzz_replay_${name} PRIVATE
    SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}" SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}")
  simox_project_target(fuzz_replay_${name})
  if(SIMOX_BUILD_TESTS)
    add_test(NAME fuzz_replay.${name}
      COMMAND fuzz_replay_${name} --seconds ${SIMOX_FUZZ_REPLAY_SECONDS} ${filter}
              --regressions ${regressions} ${corpus} ${ARG_SEEDS})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()

  if(SIMOX_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${SIMOX_FUZZ_CORE})
    target_compile_definitions(fuzz_${name} PRIVATE
      SIMOX_SHARED_DIR="${SIMOX_SHARED_DIR}" SIMOX_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    simox_project_target(fuzz_${name})
    add_dependencies(simox-fuzzers fuzz_${name} fuzz_replay_${name})
    # What scripts/fuzz.sh needs to run it: the seed filter and paths, one argument a line.
    set(seed_args ${filter} ${corpus} ${ARG_SEEDS})
    string(REPLACE ";" "\n" seed_args "${seed_args}")
    file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${name}.seeds "${seed_args}\n")
    file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${name}.regressions "${regressions}\n")
  endif()
  set(SIMOX_FUZZ_HARNESSES ${SIMOX_FUZZ_HARNESSES} ${name} CACHE INTERNAL "")
endfunction()

# The code the harnesses reach: in the fuzz preset a static library of the core modules they use,
# compiled exactly as libsimox-core's objects are (same flags, so ccache shares them), so that
# `make fuzz` compiles about a third of the core with clang instead of all of it; elsewhere the
# core itself. A harness that needs another module adds its folder to the list.
if(SIMOX_FUZZ)
  add_custom_target(simox-fuzzers)
  file(REMOVE_RECURSE ${CMAKE_BINARY_DIR}/fuzz)
  get_target_property(core_sources simox-core SOURCES)
  # Of the workspace module only the map and its files (the fills need collision and kinematics).
  list(FILTER core_sources INCLUDE REGEX "/core/src/((core|geometry|io|math|model|plugin|xml)/[^/]*|workspace/workspace_(map|file))\\.cpp$")
  # The built-in plugins (and the discovery that registers them) pull in every other module.
  list(FILTER core_sources EXCLUDE REGEX "/(builtin_plugins|plugin_discovery|plugin_options)\\.cpp$")
  add_library(simox-fuzz-core STATIC ${core_sources})
  get_target_property(core_definitions simox-core COMPILE_DEFINITIONS)
  get_target_property(core_includes simox-core INCLUDE_DIRECTORIES)
  target_compile_definitions(simox-fuzz-core PUBLIC ${core_definitions} PRIVATE simox_core_EXPORTS)
  target_include_directories(simox-fuzz-core PUBLIC ${core_includes})
  # What those modules link (core/src/plugin/sources.cmake; imported targets are per folder).
  find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
  find_package(tomlplusplus 3 REQUIRED)
  find_package(BZip2 REQUIRED)
  target_link_libraries(simox-fuzz-core PUBLIC Eigen3::Eigen Threads::Threads Boost::headers Boost::filesystem
    tomlplusplus::tomlplusplus BZip2::BZip2 ${CMAKE_DL_LIBS})
  simox_project_target(simox-fuzz-core)
  set(SIMOX_FUZZ_CORE simox-fuzz-core)
else()
  set(SIMOX_FUZZ_CORE Simox::core)
endif()

set(shared ${SIMOX_SHARED_DIR}/data)
set(data ${SIMOX_PROJECT_DATA_DIR})
set(test_data ${CMAKE_SOURCE_DIR}/tests/data)

simox_fuzz_harness(robot_xml EXT .xml CONTAINS "<Robot " SEEDS ${data} ${test_data} ${shared}/simox)
simox_fuzz_harness(object_xml EXT .xml CONTAINS "<ManipulationObject" "<Obstacle" SEEDS ${data} ${test_data} ${shared}/simox)
simox_fuzz_harness(scene_xml EXT .xml CONTAINS "<Scene" SEEDS ${data} ${test_data} ${shared}/simox)
simox_fuzz_harness(stl EXT .stl SEEDS ${data} ${test_data} ${shared})
simox_fuzz_harness(obj EXT .obj SEEDS ${data} ${test_data} ${shared})
simox_fuzz_harness(config_toml EXT .toml SEEDS ${data} ${test_data})

simox_fuzz_harness(urdf EXT .urdf SEEDS ${data} ${test_data} ${shared}/urdf)
simox_fuzz_harness(mjcf EXT .xml CONTAINS "<mujoco" SEEDS ${data} ${test_data} ${shared}/mjcf)

# SRDF: a fixed URDF arm (in the harness) with the input as its SRDF; ../shared's SRDFs name
# other robots' links, so they mostly reach the reader's warnings.
simox_fuzz_harness(srdf EXT .srdf SEEDS ${shared}/urdf)
# The reachability/manipulability files: the seed corpus (tests/fuzz/corpus/workspace/, every
# layout) is written by serializeWorkspace (test_workspace_file's FuzzCorpusIsWhatTheWriterWrites
# checks that it still is).
simox_fuzz_harness(workspace)
