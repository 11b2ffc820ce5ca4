vfsim_add_plugin(vfsim_wra_tract SOURCES plugin.cpp wra_tract.cpp wra_tube.cpp)
vfsim_add_test(test_wra_tract SOURCES test_wra_tract.cpp wra_tract.cpp wra_tube.cpp
                              ../bernoulli_separation/bernoulli_separation.cpp)
