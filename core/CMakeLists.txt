add_subdirectory(method)
add_subdirectory(cell)
