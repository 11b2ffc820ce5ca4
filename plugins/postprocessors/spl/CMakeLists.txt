vfsim_add_plugin(vfsim_spl SOURCES plugin.cpp spl.cpp)
vfsim_add_test(test_spl SOURCES test_spl.cpp spl.cpp)
