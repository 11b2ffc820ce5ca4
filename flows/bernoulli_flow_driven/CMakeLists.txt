vfsim_add_plugin(vfsim_bernoulli_flow_driven SOURCES plugin.cpp bernoulli_flow_driven.cpp
  ../bernoulli_separation/bernoulli_separation.cpp)
vfsim_add_test(test_bernoulli_flow_driven SOURCES test_bernoulli_flow_driven.cpp bernoulli_flow_driven.cpp
  ../bernoulli_separation/bernoulli_separation.cpp)
