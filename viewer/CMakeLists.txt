add_subdirectory(render)
add_subdirectory(interact)
add_subdirectory(hes-conv)
add_subdirectory(hes-view)
