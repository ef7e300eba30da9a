add_subdirectory(core)
add_subdirectory(flow)
add_subdirectory(io)
add_subdirectory(app)
