# The 2D flows' sources are compiled in: each strip is one of them (hidden visibility keeps the
# copies private to this plugin).
set(strip_sources bernoulli_strips.cpp strip_layout.cpp ../bernoulli_separation/bernoulli_separation.cpp
    ../bernoulli_fixed_separation/bernoulli_fixed_separation.cpp)
vfsim_add_plugin(vfsim_bernoulli_strips SOURCES plugin.cpp ${strip_sources})
vfsim_add_test(test_bernoulli_strips SOURCES test_bernoulli_strips.cpp ${strip_sources})
