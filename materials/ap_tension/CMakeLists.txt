vfsim_add_plugin(vfsim_ap_tension SOURCES plugin.cpp ap_tension.cpp)
vfsim_add_test(test_ap_tension SOURCES test_ap_tension.cpp ap_tension.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp
  ${CMAKE_SOURCE_DIR}/materials/kelvin_voigt/kelvin_voigt.cpp LIBS vfsim_kernel_internal)
