# The `simox` command line tool: one file per command in commands/, listed in main.cpp's table.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB SIMOX_TOOL_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
# What the commands share with the viewer (a scene made ready for planning, ...) is in apps/common.
add_executable(simox main.cpp ${SIMOX_TOOL_COMMANDS} ${SIMOX_SANITIZER_DEFAULTS})
target_include_directories(simox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The demo's data: an installed tool reads PREFIX/share/simox (installed below), found beside its
# executable; only the build tree's executable (in SIMOX_TOOL_BUILD_BIN_DIR) reads the sources'.
target_compile_definitions(simox PRIVATE SIMOX_TOOL_PROJECT_DATA_DIR="${SIMOX_PROJECT_DATA_DIR}"
  SIMOX_TOOL_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(simox PRIVATE simox-app-common Simox::VirtualRobot nlohmann_json::nlohmann_json)
# bin/ -> lib/, so an install in any prefix finds its libsimox-core.
set_target_properties(simox PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
simox_project_target(simox)
install(TARGETS simox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${SIMOX_PROJECT_DATA_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/simox)

# MPI (optional): `mpirun -n K simox reach build ...` splits the sample blocks over the ranks and
# reduces the maps onto rank 0. Without MPI the tool builds and runs on one process.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_link_libraries(simox PRIVATE MPI::MPI_C)
  target_compile_definitions(simox PRIVATE SIMOX_HAVE_MPI=1)
  message(STATUS "simox reach: MPI found (${MPI_C_LIBRARY_VERSION_STRING}), mpirun support on")
else()
  message(STATUS "simox reach: MPI not found, mpirun support off")
endif()
