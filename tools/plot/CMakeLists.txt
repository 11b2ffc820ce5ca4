# libvfsim_plot: `vfsim plot` finds plot_study.py relative to the executable — build/share/vfsim/
# in the build tree, share/vfsim/ in an installed prefix (configure_file re-copies it when it
# changes) — and execs Debian's python3 on it.
vfsim_add_tool(plot plot.cpp)
configure_file(plot_study.py ${CMAKE_BINARY_DIR}/share/vfsim/plot_study.py COPYONLY)
install(FILES plot_study.py DESTINATION share/vfsim)
configure_file(plot_growth.py ${CMAKE_BINARY_DIR}/share/vfsim/plot_growth.py COPYONLY)
install(FILES plot_growth.py DESTINATION share/vfsim)
