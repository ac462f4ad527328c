# The LCM bridge, over real LCM (UDP multicast on loopback). Each test talks on its
# own port, so they run in parallel; they all need the multicast route the
# bridge.multicast_route fixture sets up (or fails on, saying why).
add_test(NAME bridge.multicast_route COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multicast_route.sh)
set_tests_properties(bridge.multicast_route PROPERTIES FIXTURES_SETUP multicast_route LABELS bridge)

function(klopfdog_bridge_gtest name)
  klopfdog_gtest(${name} ${ARGN})
  # Discovered tests inherit these through TEST_INCLUDE_FILES properties.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_fixture.cmake)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_fixture.cmake
       "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\${t} PROPERTIES FIXTURES_REQUIRED multicast_route)\nendforeach()\n")
endfunction()

klopfdog_bridge_gtest(test_bridge_messages
  SOURCES test_bridge_messages.cpp
  LIBS klopfdog_bridge
  LABELS bridge)

klopfdog_bridge_gtest(test_bridge_no_allocation
  SOURCES test_bridge_no_allocation.cpp
  LIBS klopfdog_brain_node klopfdog_brain_config klopfdog_test_support
  LABELS bridge realtime)

klopfdog_gtest(test_study_brain
  SOURCES test_study_brain.cpp
  LIBS klopfdog_brain_node klopfdog_brain_config
  LABELS bridge study)

klopfdog_bridge_gtest(test_bridge_brain_process
  SOURCES test_bridge_brain_process.cpp
  LIBS klopfdog_bridge
  LABELS bridge)
add_dependencies(test_bridge_brain_process klopfdog-brain)

# Replay checks on logs written here and on a session an older build recorded
# (data/README.md); no LCM traffic.
klopfdog_gtest(test_bridge_replay
  SOURCES test_bridge_replay.cpp
  LIBS klopfdog_brain_node klopfdog_brain_config
  LABELS bridge)
target_compile_definitions(test_bridge_replay PRIVATE KLOPFDOG_BRIDGE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_bridge_replay klopfdog-brain klopfdog-study-report klopfdog-plot-brain)

# The brain process must not carry the simulator's libraries.
add_test(NAME bridge.brain_links_no_simulator
         COMMAND sh -c "! ldd \"$0\" | grep -E 'libode|libOSMesa|libopencv|libGL[.]so'" $<TARGET_FILE:klopfdog-brain>)
set_tests_properties(bridge.brain_links_no_simulator PROPERTIES LABELS bridge)

# lcm-spy finds every klopfdog type in the jar the build makes (no window needed).
add_test(NAME bridge.lcm_spy_finds_types COMMAND ${CMAKE_SOURCE_DIR}/tools/lcm-spy.sh --check)
set_tests_properties(bridge.lcm_spy_finds_types PROPERTIES LABELS bridge PASS_REGULAR_EXPRESSION "decode 12 klopfdog LCM types"
                     ENVIRONMENT KLOPFDOG_LCMTYPES_JAR=${CMAKE_BINARY_DIR}/share/java/klopfdog-lcmtypes.jar)

# In a network namespace of its own (only a downed loopback: no route at all) the
# brain refuses to start and names the fix. unshare -n needs root; without it this
# fails and says so.
add_test(NAME bridge.no_route_names_the_fix
         COMMAND sh -c "unshare -n true 2>/dev/null || { echo 'cannot unshare -n (needs root): the no-route message is unchecked'; exit 1; }; unshare -n \"$0\" --config \"$1\""
                 $<TARGET_FILE:klopfdog-brain> ${CMAKE_SOURCE_DIR}/config/natural-training.yaml)
set_tests_properties(bridge.no_route_names_the_fix PROPERTIES LABELS bridge
                     PASS_REGULAR_EXPRESSION "no route to the LCM multicast group.*ip route add 224.0.0.0/4 dev lo")

# Body loop and brain service in one process on LCM's memq:// (no network).
klopfdog_gtest(test_one_path
  SOURCES test_one_path.cpp
  LIBS klopfdog_brain_node klopfdog_brain_config
  LABELS bridge)
