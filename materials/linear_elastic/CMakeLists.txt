vfsim_add_plugin(vfsim_linear_elastic SOURCES plugin.cpp linear_elastic.cpp)
