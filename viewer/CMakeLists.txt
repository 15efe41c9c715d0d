add_subdirectory(hes-conv)
