# libvfsim_conform: `vfsim conform LIB.so` (conform.hpp), the generic checks of each plugin kind.
vfsim_add_tool(conform conform.cpp checks.cpp material_checks.cpp viscosity_checks.cpp block_checks.cpp body_law_checks.cpp surface_checks.cpp
  flow_checks.cpp contact_checks.cpp spread.cpp postprocessor_checks.cpp)
