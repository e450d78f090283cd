# simox_project_target(TARGET): the flags every target of the project's own code gets.
function(simox_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
  # GCC's -Wshadow=local; clang (the fuzz preset) spells the same check -Wshadow-uncaptured-local.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(${target} PRIVATE -Wshadow-uncaptured-local)
  else()
    target_compile_options(${target} PRIVATE -Wshadow=local)
  endif()
  if(SIMOX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
