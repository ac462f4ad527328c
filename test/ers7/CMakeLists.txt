# The real ERS-7's link (docs/protocol.md): the robot's crypto and the codec, the ers7
# backend against the emulated dog over loopback sockets (lossy, cut, restarted, attacked),
# the whole chain of processes, and the decoder under libFuzzer.
klopfdog_gtest(test_ers7_protocol
  SOURCES test_crypto.cpp test_protocol.cpp test_ers7_body_lifecycle.cpp
  LIBS klopfdog_ers7_link klopfdog_openr_objects
  LABELS ers7)

klopfdog_gtest(test_ers7_link
  SOURCES test_link_faults.cpp
  LIBS klopfdog_ers7_link klopfdog_openr_objects klopfdog_sim_openr_port
  LABELS ers7)

# The robot's protocol sources compile alone as C++98, as the on-robot object's do.
set(protocol_sources wire.cpp sha256.cpp crc32.cpp nonce.cpp)
list(TRANSFORM protocol_sources PREPEND ${PROJECT_SOURCE_DIR}/robot/protocol/)
add_test(NAME ers7.protocol_cxx98_sources
         COMMAND ${PROJECT_SOURCE_DIR}/test/openr/cxx98_sources.sh ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR}/robot/openr_host/include ${PROJECT_SOURCE_DIR}/robot/include
                 ${PROJECT_SOURCE_DIR}/robot/openr ${PROJECT_SOURCE_DIR}/robot/protocol ${protocol_sources})
set_tests_properties(ers7.protocol_cxx98_sources PROPERTIES LABELS ers7)

# The whole chain of processes over real LCM: it needs the multicast route (test/bridge).
klopfdog_gtest(test_ers7_chain
  SOURCES test_ers7_chain.cpp test_body_camera.cpp
  LIBS klopfdog_bridge klopfdog_ers7_link
  LABELS ers7 bridge)
add_dependencies(test_ers7_chain klopfdog-body klopfdog-brain klopfdog-ers7-emulator)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/chain_fixture.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/chain_fixture.cmake
     "foreach(t IN LISTS test_ers7_chain_TESTS)\n  set_tests_properties(\${t} PROPERTIES FIXTURES_REQUIRED multicast_route)\nendforeach()\n")

# Study mode with a person and the emulated dog: console, study brain, body and emulator.
klopfdog_gtest(test_ers7_study
  SOURCES test_ers7_study.cpp
  LIBS klopfdog_bridge
  LABELS ers7 study bridge)
add_dependencies(test_ers7_study klopfdog-body klopfdog-brain klopfdog-ers7-emulator klopfdog-study-console
                 klopfdog-study-report klopfdog-plot-brain)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/study_fixture.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/study_fixture.cmake
     "foreach(t IN LISTS test_ers7_study_TESTS)\n  set_tests_properties(\${t} PROPERTIES FIXTURES_REQUIRED multicast_route)\nendforeach()\n")

# libFuzzer on the protocol decoder (test/fuzz/libfuzzer.cmake: built by clang apart
# from the build's own compiler, or a test that fails saying what to install); ctest
# runs it for 5 s (docs/protocol.md has the long run).
if(KLOPFDOG_FUZZ)
  include(${PROJECT_SOURCE_DIR}/test/fuzz/libfuzzer.cmake)
  klopfdog_fuzz_test(fuzz_protocol_decoder
    TEST ers7.fuzz_protocol_decoder
    STD c++17
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_protocol_decoder.cpp ${protocol_sources}
            ${PROJECT_SOURCE_DIR}/robot/openr/link_config.cpp
    FLAGS -I${PROJECT_SOURCE_DIR}/robot/protocol -I${PROJECT_SOURCE_DIR}/robot/openr -I${PROJECT_SOURCE_DIR}/robot/include
    SECONDS 5
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds
    LABELS ers7 fuzz)
endif()

# Allocation counting replaces malloc and operator new, so it is a binary of its own.
klopfdog_gtest(test_ers7_link_no_allocation
  SOURCES test_link_no_allocation.cpp
  LIBS klopfdog_ers7_link klopfdog_openr_objects klopfdog_sim_openr_port klopfdog_test_support
  LABELS ers7 realtime)
