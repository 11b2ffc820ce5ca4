vfsim_add_plugin(vfsim_kelvin_voigt SOURCES plugin.cpp kelvin_voigt.cpp)
vfsim_add_test(test_kelvin_voigt SOURCES test_kelvin_voigt.cpp kelvin_voigt.cpp)
