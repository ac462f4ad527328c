add_subdirectory(camera)
add_subdirectory(world)
add_subdirectory(body)
add_subdirectory(openr_port)
