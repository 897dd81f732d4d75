add_subdirectory(common)
add_subdirectory(surface)
add_subdirectory(dem)
add_subdirectory(cli)
