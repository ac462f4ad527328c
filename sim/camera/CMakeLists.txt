# The simulated nose camera: offscreen OpenGL (OSMesa), no physics.
add_library(klopfdog_sim_camera STATIC camera_renderer.cpp camera_geometry.cpp)
target_include_directories(klopfdog_sim_camera PUBLIC ${CMAKE_SOURCE_DIR}/sim/include ${CMAKE_SOURCE_DIR}/robot/include)
target_link_libraries(klopfdog_sim_camera PUBLIC klopfdog::opencv PRIVATE klopfdog::osmesa)
klopfdog_warnings(klopfdog_sim_camera)

# The physics world as the nose camera sees it, for the simulated body and the OPEN-R port.
add_library(klopfdog_sim_nose_camera STATIC nose_camera_scene.cpp)
target_link_libraries(klopfdog_sim_nose_camera PUBLIC klopfdog_sim_camera klopfdog_sim_world)
klopfdog_warnings(klopfdog_sim_nose_camera)
