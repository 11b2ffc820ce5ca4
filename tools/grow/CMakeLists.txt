# libvfsim_grow: `vfsim grow` finds the growth driver (grow_study.py and its modules, Python 3
# standard library only) relative to the executable — build/share/vfsim/grow/ in the build tree,
# share/vfsim/grow/ in an installed prefix — and execs Debian's python3 on it.
vfsim_add_tool(grow grow.cpp)
set(VFSIM_GROW_SCRIPTS grow_study.py growth_config.py growth_mesh.py growth_fields.py growth_law.py
    compensation.py voicing.py growth_table.py neutral_rate.py)
foreach(f ${VFSIM_GROW_SCRIPTS})
  configure_file(${f} ${CMAKE_BINARY_DIR}/share/vfsim/grow/${f} COPYONLY)
endforeach()
install(FILES ${VFSIM_GROW_SCRIPTS} DESTINATION share/vfsim/grow)
