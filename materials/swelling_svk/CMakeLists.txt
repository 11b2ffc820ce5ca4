vfsim_add_plugin(vfsim_swelling_svk SOURCES plugin.cpp swelling_svk.cpp)
vfsim_add_test(test_swelling_svk SOURCES test_swelling_svk.cpp swelling_svk.cpp)
