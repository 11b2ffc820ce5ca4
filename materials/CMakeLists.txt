# One folder per law; each builds one plugin library.
add_subdirectory(linear_elastic)
add_subdirectory(swelling_svk)
add_subdirectory(kelvin_voigt)
add_subdirectory(epithelium_membrane)
add_subdirectory(swelling_neohookean)
add_subdirectory(incompressible_swelling)
add_subdirectory(rayleigh_damping)
add_subdirectory(ap_tension)
