# Strict warnings on our own code only (third-party headers come in as SYSTEM includes).
function(vfsim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
