vfsim_add_plugin(vfsim_cover_volume SOURCES plugin.cpp cover_volume.cpp)
vfsim_add_test(test_cover_volume SOURCES test_cover_volume.cpp cover_volume.cpp)
