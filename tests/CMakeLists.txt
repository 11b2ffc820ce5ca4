# Kernel tests; each law folder registers its own tests next to its code.
add_subdirectory(unit)
add_subdirectory(abi)
add_subdirectory(cli)
add_subdirectory(validation)
add_subdirectory(physics)
