vfsim_add_plugin(vfsim_strain_energy SOURCES plugin.cpp strain_energy.cpp)
vfsim_add_test(test_strain_energy SOURCES test_strain_energy.cpp strain_energy.cpp
  ${CMAKE_SOURCE_DIR}/materials/swelling_svk/swelling_svk.cpp)
