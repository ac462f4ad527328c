# Every test asserts behaviour; a test that cannot run fails and says why.
add_library(klopfdog_test_support STATIC support/allocation_counter.cpp)
target_include_directories(klopfdog_test_support PUBLIC support)
klopfdog_warnings(klopfdog_test_support)

# klopfdog_gtest(NAME SOURCES... LIBS libs... [LABELS labels...])
function(klopfdog_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
                                             KLOPFDOG_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  klopfdog_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  # Labels are set after discovery: a list passed through gtest's PROPERTIES loses
  # all but its first entry.
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "foreach(t IN LISTS ${name}_TESTS)\n  set_tests_properties(\${t} PROPERTIES LABELS \"${ARG_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

include(GoogleTest)

klopfdog_gtest(test_core
  SOURCES core/test_network.cpp core/test_acquisition.cpp core/test_config_file.cpp
          core/test_weights_file.cpp core/test_protocol.cpp core/test_study_sets.cpp
  LIBS klopfdog_brain_config
  LABELS core)

# Allocation counting replaces malloc and operator new for the whole binary, so
# it lives in a binary of its own.
klopfdog_gtest(test_core_no_allocation
  SOURCES core/test_no_allocation.cpp
  LIBS klopfdog_core klopfdog_test_support
  LABELS core realtime)

# Command-line behaviour: exit codes and messages, run on the real binaries.
add_test(NAME cli.protocol COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/protocol.sh
         $<TARGET_FILE:klopfdog> ${CMAKE_SOURCE_DIR}/config ${CMAKE_CURRENT_SOURCE_DIR}/cli/data)
add_test(NAME cli.demo COMMAND $<TARGET_FILE:klopfdog> demo)
set_tests_properties(cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "all three buttons conditioned")
add_test(NAME cli.sim COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim.sh $<TARGET_FILE:klopfdog>)
set_tests_properties(cli.protocol cli.sim PROPERTIES LABELS cli)

# Our C++ is as clang-format writes it (.clang-format at the top; the on-robot folders
# add C++98's rule of their own).
find_program(KLOPFDOG_CLANG_FORMAT NAMES clang-format-14 clang-format)
add_test(NAME format.clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh "${KLOPFDOG_CLANG_FORMAT}"
                                          ${CMAKE_SOURCE_DIR})
set_tests_properties(format.clang_format PROPERTIES LABELS format)

if(KLOPFDOG_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(vision)
add_subdirectory(sim)
add_subdirectory(robot)
add_subdirectory(bridge)
add_subdirectory(openr)
add_subdirectory(openr_programs)
add_subdirectory(body)
add_subdirectory(study)
add_subdirectory(slurm)
if(KLOPFDOG_WEB)
  add_subdirectory(web)
endif()
add_subdirectory(ers7)
if(KLOPFDOG_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(m32)
add_subdirectory(robot_cpu)
