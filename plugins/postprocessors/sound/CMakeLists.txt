# sound.wav via libsndfile (Debian libsndfile1-dev, found by pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
vfsim_add_plugin(vfsim_sound SOURCES plugin.cpp sound.cpp resample.cpp)
target_link_libraries(vfsim_sound PRIVATE PkgConfig::SNDFILE)
vfsim_add_test(test_sound SOURCES test_sound.cpp sound.cpp resample.cpp LIBS PkgConfig::SNDFILE)
