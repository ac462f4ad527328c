# The robot's 32-bit world (test/m32/m32.sh): every on-robot source and every stand-in SDK
# header alone with g++ -m32 -std=c++98 -pedantic -Wall -Werror, and the robot-side unit tests
# (codec, SHA-256/HMAC, CRC, motion, safety rules) built and run as a 32-bit program against a
# 32-bit GoogleTest compiled from Debian's libgtest-dev. Without g++-multilib they fail and say so.
foreach(mode sources headers unit)
  add_test(NAME m32.robot_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/m32.sh ${mode} ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${mode} $<TARGET_FILE:klopfdog_stubgen2>)
endforeach()
set_tests_properties(m32.robot_sources m32.robot_headers m32.robot_unit PROPERTIES LABELS "m32;robot" TIMEOUT 600)
