vfsim_add_plugin(vfsim_von_mises SOURCES plugin.cpp von_mises.cpp)
vfsim_add_test(test_von_mises SOURCES test_von_mises.cpp von_mises.cpp)
