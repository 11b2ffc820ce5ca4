# One folder per law; each builds one plugin library.
add_subdirectory(cubic_penalty)
