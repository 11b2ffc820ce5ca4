# The swelling helpers (v_eff, c_v, stiffness_law) are compiled from swelling_svk's source, so
# the two laws share the swelling convention by construction.
set(svk ${CMAKE_CURRENT_SOURCE_DIR}/../swelling_svk/swelling_svk.cpp)
vfsim_add_plugin(vfsim_swelling_neohookean SOURCES plugin.cpp swelling_neohookean.cpp ${svk})
vfsim_add_test(test_swelling_neohookean SOURCES test_swelling_neohookean.cpp swelling_neohookean.cpp ${svk})
