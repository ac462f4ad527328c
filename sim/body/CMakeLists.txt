# The simulated ERS-7 behind the HAL's Body interface.
add_library(klopfdog_sim_body STATIC sim_body.cpp views.cpp)
target_link_libraries(klopfdog_sim_body PUBLIC klopfdog_hal klopfdog_sim_world klopfdog_sim_camera klopfdog_vision
                      PRIVATE klopfdog_sim_nose_camera)
klopfdog_warnings(klopfdog_sim_body)
