# The code that runs on the dog, tested for the CPU it runs on. The tests here (byte order
# and alignment on the wire, the camera copy, bit-exact motion and safety) run in every
# build; the robot-only build (preset mipsel: cmake/toolchains/mipsel-linux-gnu.cmake) runs
# them with every other on-robot unit test as MIPS programs under qemu-mipsel (mipsel.cmake).
set(robot_cpu_tests test_wire_bytes.cpp test_bit_exact.cpp test_camera_copy.cpp)
list(TRANSFORM robot_cpu_tests PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
if(KLOPFDOG_ROBOT_ONLY)
  include(mipsel.cmake)
else()
  klopfdog_gtest(test_robot_cpu
    SOURCES ${robot_cpu_tests}
    LIBS klopfdog_openr_link klopfdog_protocol klopfdog_motion
    LABELS robot)
endif()
