# The motion module and the ODE-simulated dog: real ODE, headless.
klopfdog_gtest(test_motion
  SOURCES test_motion.cpp
  LIBS klopfdog_motion
  LABELS motion)

klopfdog_gtest(test_sim_world
  SOURCES test_sim_posture.cpp test_sim_walk.cpp test_sim_sensors.cpp test_sim_determinism.cpp test_sim_rest.cpp
  LIBS klopfdog_sim_world klopfdog_motion
  LABELS sim)

# The simulated ERS-7 behind the HAL.
klopfdog_gtest(test_sim_body
  SOURCES test_sim_body.cpp
  LIBS klopfdog_sim_body
  LABELS sim)
klopfdog_gtest(test_sim_body_no_allocation
  SOURCES test_sim_body_no_allocation.cpp
  LIBS klopfdog_sim_body klopfdog_test_support
  LABELS sim realtime)
