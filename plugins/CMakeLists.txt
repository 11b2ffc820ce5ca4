# Plugins that are neither laws nor flows nor contacts; one folder per kind.
add_subdirectory(postprocessors)
