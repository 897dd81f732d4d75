add_subdirectory(surface)
add_subdirectory(dem)
add_subdirectory(cli)
