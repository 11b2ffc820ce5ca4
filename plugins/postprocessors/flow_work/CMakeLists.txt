vfsim_add_plugin(vfsim_flow_work SOURCES plugin.cpp flow_work.cpp)
vfsim_add_test(test_flow_work SOURCES test_flow_work.cpp flow_work.cpp)
