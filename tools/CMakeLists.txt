# The tools built on the kernel, one static library each, linked into the vfsim executable
# (app/). Each sees the kernel's internal headers through vfsim::kernel_internal and its own
# headers as "<tool>/<file>.hpp" from this folder. Static: they are not part of the SDK, so an
# install holds libvfsim_kernel alone and an out-of-tree plugin can link nothing else.
#
#   sweep/    `vfsim sweep`: parameter studies as child processes (+ mpi/, libvfsim_mpi.so)
#   conform/  `vfsim conform`: the conformance suite every plugin must pass
#   docs/     `vfsim describe`, `vfsim schema`: Markdown and JSON Schema from the declarations
#   plot/     `vfsim plot`: the paper's figures (hands over to plot_study.py)
#   grow/     `vfsim grow`: swelling-growth studies (hands over to grow_study.py)
set(VFSIM_TOOLS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(vfsim_add_tool name)
  add_library(vfsim_${name} STATIC ${ARGN})
  add_library(vfsim::${name} ALIAS vfsim_${name})
  target_include_directories(vfsim_${name} PUBLIC ${VFSIM_TOOLS_DIR})
  target_link_libraries(vfsim_${name} PUBLIC vfsim::kernel_internal)
  vfsim_warnings(vfsim_${name})
endfunction()

add_subdirectory(sweep)
add_subdirectory(conform)
add_subdirectory(docs)
add_subdirectory(plot)
add_subdirectory(grow)
add_subdirectory(analysis)
