# klopfdog's on-robot OPEN-R objects on the host stand-in, against the simulated dog.
klopfdog_gtest(test_openr
  SOURCES test_lifecycle.cpp test_safety.cpp test_link.cpp
  LIBS klopfdog_openr_objects klopfdog_sim_openr_port klopfdog_sim_body klopfdog_ers7_link
  LABELS openr)

# Allocation counting replaces malloc and operator new, so it is a binary of its own.
klopfdog_gtest(test_openr_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS klopfdog_openr_objects klopfdog_sim_openr_port klopfdog_test_support
  LABELS openr realtime)

# Every on-robot source compiles alone as C++98 with warnings as errors, against the
# stand-in's headers, independent of the build's own flags.
set(openr_sources KlopfBody.cc link.cpp link_config.cpp safety.cpp ant_link.cpp)
list(TRANSFORM openr_sources PREPEND ${PROJECT_SOURCE_DIR}/robot/openr/)
add_test(NAME openr.cxx98_sources
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cxx98_sources.sh ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR}/robot/openr_host/include ${PROJECT_SOURCE_DIR}/robot/include
                 ${PROJECT_SOURCE_DIR}/robot/openr ${CMAKE_BINARY_DIR}/robot/openr/openr_stub ${openr_sources})
set_property(TEST openr.cxx98_sources APPEND PROPERTY ENVIRONMENT KLOPFDOG_CXX98_EXTRA_INCLUDE=${PROJECT_SOURCE_DIR}/robot/protocol)
# klopfdog's own stick (KLOPFBDY.BIN loaded from the build's openr-stick/): KlopfBody's lines
# carry its name, its link figures come at DoStop, the emulator's cycle figures after them.
add_test(NAME openr.emulator_cli
         COMMAND $<TARGET_FILE:klopfdog> ers7-emulator --seconds 2 --port 0 --no-camera --report-motion)
set_tests_properties(openr.emulator_cli PROPERTIES PASS_REGULAR_EXPRESSION
  "listening on 127.0.0.1:[0-9]+.*\\[KlopfBody\\] motion t_us=[0-9]+ action=stand walking=0 state=running.*\\[KlopfBody\\] link: sessions 0, bytes sent 0.*cycles 6[0-9], start lateness")
# A stick that is not one is refused before anything runs.
add_test(NAME openr.emulator_bad_stick
         COMMAND $<TARGET_FILE:klopfdog> ers7-emulator --memory-stick ${CMAKE_CURRENT_SOURCE_DIR} --seconds 1)
set_tests_properties(openr.emulator_bad_stick PROPERTIES LABELS openr
  PASS_REGULAR_EXPRESSION "test/openr: no OPEN-R directory: not a memory stick")
set_tests_properties(openr.cxx98_sources openr.emulator_cli PROPERTIES LABELS openr)

# The host OPEN-R SDK (robot/openr_host/sdk): its tools alone, and robot/openr/Makefile run
# through it out of the source tree, its memory stick checked and its .bin dlopen'ed as the
# emulator's loader does.
add_executable(openr_bin_check bin_check.cpp)
target_link_libraries(openr_bin_check PRIVATE klopfdog_openr_host ${CMAKE_DL_LIBS})
klopfdog_warnings(openr_bin_check)
add_test(NAME openr.sdk_tools COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk_tools.sh ${KLOPFDOG_OPENR_SDK}
                                      ${CMAKE_CURRENT_BINARY_DIR}/sdk_tools)
add_test(NAME openr.makefile_klopfbody
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/makefile_build.sh ${KLOPFDOG_GNU_MAKE} ${KLOPFDOG_OPENR_SDK}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/makefile_klopfbody $<TARGET_FILE:openr_bin_check>)
set_tests_properties(openr.sdk_tools openr.makefile_klopfbody PROPERTIES LABELS openr TIMEOUT 300)

# The memory-stick loader, with two small objects built as the host SDK's mkbin builds a .bin.
find_package(ZLIB REQUIRED)  # the test gzips objects as Sony's install does
foreach(role subject observer)
  add_library(openr_fake_${role} MODULE stick/fake_object.cc)
  target_include_directories(openr_fake_${role} PRIVATE ${PROJECT_SOURCE_DIR}/robot/openr_host/include
                                                        ${PROJECT_SOURCE_DIR}/robot/openr_host/include/R4000)
  target_link_libraries(openr_fake_${role} PRIVATE klopfdog_openr_host)
  target_link_options(openr_fake_${role} PRIVATE -Wl,--wrap=fopen -Wl,--wrap=open)
  set_target_properties(openr_fake_${role} PROPERTIES PREFIX "" SUFFIX ".bin")
endforeach()
target_compile_definitions(openr_fake_subject PRIVATE FAKE_ROLE=1)
target_compile_definitions(openr_fake_observer PRIVATE FAKE_ROLE=2)
klopfdog_gtest(test_openr_memory_stick
  SOURCES test_memory_stick.cpp
  LIBS klopfdog_openr_host ZLIB::ZLIB
  LABELS openr)
target_compile_definitions(test_openr_memory_stick PRIVATE
  FAKE_SUBJECT_BIN="$<TARGET_FILE:openr_fake_subject>" FAKE_OBSERVER_BIN="$<TARGET_FILE:openr_fake_observer>")
add_dependencies(test_openr_memory_stick openr_fake_subject openr_fake_observer)

# The robot's semantics on the host (docs: robot/openr_host/src/cycle.cpp, openr_api.cpp,
# camera.cpp), with a probe object whose stub the host stubgen2 writes.
set(PROBE_STUB_DIR ${CMAKE_CURRENT_BINARY_DIR}/probe_stub)
file(MAKE_DIRECTORY ${PROBE_STUB_DIR})
add_custom_command(
  OUTPUT ${PROBE_STUB_DIR}/ProbeStub.cc ${PROBE_STUB_DIR}/ProbeStub.h ${PROBE_STUB_DIR}/def.h ${PROBE_STUB_DIR}/entry.h
  COMMAND klopfdog_stubgen2 ${CMAKE_CURRENT_SOURCE_DIR}/probe/stub.cfg
  WORKING_DIRECTORY ${PROBE_STUB_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/probe/stub.cfg klopfdog_stubgen2
  COMMENT "stubgen2 test/openr/probe/stub.cfg"
  VERBATIM)
add_library(openr_probe STATIC probe/Probe.cc ${PROBE_STUB_DIR}/ProbeStub.cc)
target_include_directories(openr_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/probe ${PROBE_STUB_DIR})
target_link_libraries(openr_probe PUBLIC klopfdog_openr_host)
klopfdog_cxx98(openr_probe)
klopfdog_gtest(test_openr_semantics
  SOURCES test_robot_semantics.cpp
  LIBS openr_probe klopfdog_sim_openr_port klopfdog_sim_body
  LABELS openr)
