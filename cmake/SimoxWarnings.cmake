# simox_project_target(TARGET): the flags every target of the project's own code gets.
function(simox_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(SIMOX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
