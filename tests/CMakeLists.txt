# Kernel tests; each law folder registers its own tests next to its code.
add_subdirectory(unit)
add_subdirectory(abi)
add_subdirectory(cli)
