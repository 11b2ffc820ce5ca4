# One folder per measure (physics-spec §7); each builds one postprocessor plugin library.
add_subdirectory(glottal_width)
add_subdirectory(spl)
add_subdirectory(von_mises)
add_subdirectory(viscous_dissipation)
add_subdirectory(collision)
add_subdirectory(cover_volume)
add_subdirectory(strain_energy)
add_subdirectory(sound)
