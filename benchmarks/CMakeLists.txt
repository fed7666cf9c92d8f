add_subdirectory(registration)
add_subdirectory(features)
add_subdirectory(cuda)
add_subdirectory(sim)
