# vfsim: the command line. Thin: main.cpp parses the arguments and calls the kernel (run, check,
# plugins) or a tool (sweep, conform, describe, schema, plot). It sits on top of both, so it
# has its own folder rather than living inside the kernel it depends on.
add_executable(vfsim main.cpp)
add_executable(vfsim::vfsim ALIAS vfsim)
target_link_libraries(vfsim PRIVATE vfsim::kernel_internal vfsim::sweep vfsim::conform vfsim::docs vfsim::plot vfsim::grow
  vfsim::analysis)
set_target_properties(vfsim PROPERTIES INSTALL_RPATH "$ORIGIN/../lib" EXPORT_NAME vfsim)
vfsim_warnings(vfsim)
install(TARGETS vfsim EXPORT vfsimTargets RUNTIME DESTINATION bin)

# The installed CMake package (vfsim::kernel, vfsim::vfsim), from this directory's scope: the
# kernel's build settings it records must not be visible to the in-tree plugins (VfsimPlugin's
# configure-time check applies to out-of-tree projects only).
include(VfsimPackage)
