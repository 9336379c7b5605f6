add_subdirectory(lamas)
