add_subdirectory(tauwalk)
