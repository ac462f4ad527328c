# The simulated ERS-7 behind the OPEN-R stand-in's OVirtualRobotComm port.
add_library(klopfdog_sim_openr_port STATIC sim_robot_comm.cpp)
target_link_libraries(klopfdog_sim_openr_port PUBLIC klopfdog_openr_host klopfdog_sim_world klopfdog_sim_camera
                                              PRIVATE klopfdog::opencv klopfdog_sim_nose_camera)
klopfdog_warnings(klopfdog_sim_openr_port)
