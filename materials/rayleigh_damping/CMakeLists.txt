vfsim_add_plugin(vfsim_rayleigh_damping SOURCES plugin.cpp rayleigh_damping.cpp)
vfsim_add_test(test_rayleigh_damping SOURCES test_rayleigh_damping.cpp rayleigh_damping.cpp
  ${CMAKE_SOURCE_DIR}/materials/linear_elastic/linear_elastic.cpp LIBS vfsim_kernel_internal)
