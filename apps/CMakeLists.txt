add_subdirectory(lwv)
