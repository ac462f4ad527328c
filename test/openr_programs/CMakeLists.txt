# OPEN-R programs written for the SDK (test/openr_programs/<program>/): each is built by its
# own SDK-style Makefile through the host SDK tree (make OPENRSDK_ROOT=.../openr-host-sdk) in a
# scratch copy under the build tree, installed on its memory-stick tree and run with
# `klopfdog ers7-emulator --memory-stick`; run_program.py checks what the objects printed
# and the joint log. Bad sticks (objcomm's, spoilt one way each) must be refused with exit 2
# and the file:line, before anything runs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(openr_programs_work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(openr_programs_run ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_program.py --source
                       ${CMAKE_CURRENT_SOURCE_DIR} --sdk ${CMAKE_BINARY_DIR}/openr-host-sdk --klopfdog
                       $<TARGET_FILE:klopfdog> --work ${openr_programs_work})

# The sticks more than one test runs (objcomm's: its program and the bad sticks; power_button's:
# it and power_battery), each built and checked once by a test the others require.
foreach(stick objcomm power_button)
  add_test(NAME openr_programs.build_${stick} COMMAND ${openr_programs_run} --build ${stick})
  set_tests_properties(openr_programs.build_${stick} PROPERTIES LABELS "openr;openr_programs" TIMEOUT 180
                                                                FIXTURES_SETUP openr_stick_${stick})
endforeach()

# Each runs the emulated dog in real time: one at a time, so that timing is the program's.
foreach(program frames16 objcomm multi_effector led_ear joint_value limp camera_bands power_button
                power_battery gcc33 sdk_headers)
  add_test(NAME openr_programs.${program} COMMAND ${openr_programs_run} --program ${program})
  set_tests_properties(openr_programs.${program} PROPERTIES LABELS "openr;openr_programs" TIMEOUT 180
                                                            RESOURCE_LOCK ers7_emulator_realtime)
endforeach()
set_tests_properties(openr_programs.objcomm PROPERTIES FIXTURES_REQUIRED openr_stick_objcomm)
set_tests_properties(openr_programs.power_button openr_programs.power_battery PROPERTIES
                     FIXTURES_REQUIRED openr_stick_power_button)

foreach(case missing_object corrupt_object truncated_gzip other_abi unknown_service unknown_system_service
             malformed_connect malformed_object_cfg)
  add_test(NAME openr_programs.bad_stick.${case} COMMAND ${openr_programs_run} --bad-stick ${case})
  set_tests_properties(openr_programs.bad_stick.${case} PROPERTIES LABELS "openr;openr_programs" TIMEOUT 60
                                                                   FIXTURES_REQUIRED openr_stick_objcomm)
endforeach()

# The programs are C++98 for the robot: each compiles alone with -m32 -std=c++98 -pedantic
# against the host SDK's headers and the stubgen2 output, as Sony's gcc 3.3 would take it
# (but gcc33, written on purpose as only gcc 3.3 and the SDK's relaxed compiler take it).
add_test(NAME openr_programs.cxx98_m32 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cxx98_m32.sh
                                               ${CMAKE_BINARY_DIR}/openr-host-sdk ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${openr_programs_work}/cxx98)
set_tests_properties(openr_programs.cxx98_m32 PROPERTIES LABELS "openr;openr_programs" TIMEOUT 300)
