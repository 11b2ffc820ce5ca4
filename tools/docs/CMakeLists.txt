# libvfsim_docs: `vfsim describe` (Markdown) and `vfsim schema` (JSON Schema), both generated from
# the plugins' ParamLists and the kernel's section table (kernel/src/input/sections.hpp).
vfsim_add_tool(docs describe.cpp schema.cpp)
