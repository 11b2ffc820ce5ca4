vfsim_add_plugin(vfsim_collision SOURCES plugin.cpp collision.cpp)
vfsim_add_test(test_collision SOURCES test_collision.cpp collision.cpp)
