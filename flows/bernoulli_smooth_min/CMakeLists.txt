vfsim_add_plugin(vfsim_bernoulli_smooth_min SOURCES plugin.cpp bernoulli_smooth_min.cpp
  ../bernoulli_separation/bernoulli_separation.cpp)
vfsim_add_test(test_bernoulli_smooth_min SOURCES test_bernoulli_smooth_min.cpp bernoulli_smooth_min.cpp
  ../bernoulli_separation/bernoulli_separation.cpp)
