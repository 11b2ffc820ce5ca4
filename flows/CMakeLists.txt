# One folder per law; each builds one plugin library.
add_subdirectory(bernoulli_separation)
add_subdirectory(bernoulli_fixed_separation)
add_subdirectory(bernoulli_strips)
add_subdirectory(wra_tract)
add_subdirectory(prescribed_flow)
add_subdirectory(bernoulli_smooth_min)
add_subdirectory(bernoulli_flow_driven)
