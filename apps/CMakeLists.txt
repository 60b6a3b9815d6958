add_subdirectory(lwv)
add_subdirectory(studio)
