add_subdirectory(registration)
add_subdirectory(cuda)
add_subdirectory(sim)
add_subdirectory(mapping)
