# The hardware-abstraction layer: the Body interface, stimuli and calibration.
add_library(klopfdog_hal STATIC body.cpp stimuli.cpp)
target_include_directories(klopfdog_hal PUBLIC ${PROJECT_SOURCE_DIR}/robot/include)
target_link_libraries(klopfdog_hal PUBLIC klopfdog_actions)
klopfdog_warnings(klopfdog_hal)
