klopfdog_gtest(test_robot
  SOURCES test_actions.cpp test_lifecycle.cpp test_stimuli.cpp
  LIBS klopfdog_hal klopfdog_calibration_file
  LABELS robot)
