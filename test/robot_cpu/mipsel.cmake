# The robot-only build's tests (preset mipsel): every on-robot unit test as a MIPS program
# under qemu-mipsel (CMAKE_CROSSCOMPILING_EMULATOR), twice: with char signed, as the dog's
# compiler has it, and unsigned, so that nothing relies on char's sign. Then the compile
# checks for the dog's own ISA (-march=mips3 -mabi=32), the on-robot objects through
# their Makefiles included.

# GoogleTest for the target, built here from Debian's sources (libgtest-dev), never fetched.
set(KLOPFDOG_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest's sources (Debian: libgtest-dev)")
if(NOT EXISTS ${KLOPFDOG_GTEST_SOURCE}/CMakeLists.txt)
  message(FATAL_ERROR "no GoogleTest sources in ${KLOPFDOG_GTEST_SOURCE}: install the Debian package libgtest-dev")
endif()
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
add_subdirectory(${KLOPFDOG_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
include(GoogleTest)

# The on-robot sources and every unit test of them that needs no PC side (KLOPFDOG_ROBOT_SIDE_ONLY).
set(robot_sources robot/motion/motion.cpp robot/actions/actions.cpp robot/protocol/wire.cpp robot/protocol/sha256.cpp
                  robot/protocol/crc32.cpp robot/protocol/nonce.cpp robot/openr/link.cpp robot/openr/link_config.cpp
                  robot/openr/safety.cpp)
list(TRANSFORM robot_sources PREPEND ${PROJECT_SOURCE_DIR}/)
set(robot_includes ${PROJECT_SOURCE_DIR}/robot/include ${PROJECT_SOURCE_DIR}/robot/openr
                   ${PROJECT_SOURCE_DIR}/robot/protocol)
set(unit_tests test/ers7/test_crypto.cpp test/ers7/test_protocol.cpp test/sim/test_motion.cpp
               test/m32/test_safety_rules.cpp)
list(TRANSFORM unit_tests PREPEND ${PROJECT_SOURCE_DIR}/)
list(APPEND unit_tests ${robot_cpu_tests})

# robot_unit_tests[SUFFIX]: the on-robot sources (C++98, as on the dog) and the tests
# (C++20), all compiled with FLAGS.
function(klopfdog_robot_unit_tests suffix)
  set(name robot_unit_tests${suffix})
  add_library(${name}_sources OBJECT ${robot_sources})
  target_include_directories(${name}_sources PRIVATE ${robot_includes})
  target_compile_options(${name}_sources PRIVATE ${ARGN})
  klopfdog_cxx98(${name}_sources)
  add_executable(${name} ${unit_tests} $<TARGET_OBJECTS:${name}_sources>)
  target_include_directories(${name} PRIVATE ${robot_includes})
  target_compile_definitions(${name} PRIVATE KLOPFDOG_ROBOT_SIDE_ONLY)
  target_compile_options(${name} PRIVATE ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  klopfdog_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "mipsel${suffix}." DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "mipsel;robot")
endfunction()
klopfdog_robot_unit_tests("")
klopfdog_robot_unit_tests(".unsigned_char" -funsigned-char)

# The dog's own ISA: Sony's gcc 3.3 builds o32 code for the R4000 family (-mips3 -mabi=32).
# Such objects do not link with Debian's MIPS32r2 libraries, so this is a compile check.
add_library(robot_sources_mips3 OBJECT ${robot_sources})
target_include_directories(robot_sources_mips3 PRIVATE ${robot_includes})
target_compile_options(robot_sources_mips3 PRIVATE -march=mips3 -mabi=32)
klopfdog_cxx98(robot_sources_mips3)

# The on-robot objects through their own Makefiles, with the SDK's variables, against an SDK
# tree whose bin/mipsel-linux-g++ makes o32 MIPS III code (mips3_sdk/); its stubgen2 is the
# host SDK's, built for this machine.
set(mips3_sdk ${CMAKE_BINARY_DIR}/openr-mips3-sdk)
file(MAKE_DIRECTORY ${mips3_sdk}/bin ${mips3_sdk}/OPEN_R/bin ${mips3_sdk}/OPEN_R/lib)
find_program(KLOPFDOG_HOST_CXX NAMES g++ c++ REQUIRED NO_CMAKE_FIND_ROOT_PATH)
find_program(KLOPFDOG_MIPSEL_STRIP ${KLOPFDOG_MIPSEL_PREFIX}-strip REQUIRED)
find_program(KLOPFDOG_MIPSEL_READELF ${KLOPFDOG_MIPSEL_PREFIX}-readelf REQUIRED)
set(stubgen2_source ${PROJECT_SOURCE_DIR}/robot/openr_host/sdk/stubgen2.cpp)
add_custom_command(OUTPUT ${mips3_sdk}/OPEN_R/bin/stubgen2
                   COMMAND ${KLOPFDOG_HOST_CXX} -std=c++20 -O1 -Wall -Wextra -Werror ${stubgen2_source}
                           -o ${mips3_sdk}/OPEN_R/bin/stubgen2
                   DEPENDS ${stubgen2_source} COMMENT "stubgen2 for this machine" VERBATIM)
add_custom_target(openr-mips3-sdk ALL DEPENDS ${mips3_sdk}/OPEN_R/bin/stubgen2)
set(executable OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
configure_file(mips3_sdk/mipsel-linux-g++.in ${mips3_sdk}/bin/mipsel-linux-g++ @ONLY FILE_PERMISSIONS ${executable})
configure_file(mips3_sdk/mkbin.in ${mips3_sdk}/OPEN_R/bin/mkbin @ONLY FILE_PERMISSIONS ${executable})
file(CREATE_LINK ${KLOPFDOG_MIPSEL_STRIP} ${mips3_sdk}/bin/mipsel-linux-strip SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/robot/openr_host/include ${mips3_sdk}/OPEN_R/include SYMBOLIC)
add_test(NAME mipsel.openr_makefile_mips3
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openr_makefile_mips3.sh ${mips3_sdk} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/makefile_mips3 ${KLOPFDOG_MIPSEL_READELF})
set_tests_properties(mipsel.openr_makefile_mips3 PROPERTIES LABELS "mipsel;robot")

# The body object's cost on the dog: cycle_cost.sh counts the instructions cycle_cost
# executes under qemu-mipsel (docs/deploy-ers7.md has the figures). The test runs it briefly
# and checks that each figure it prints is a positive count.
add_executable(cycle_cost cycle_cost.cpp $<TARGET_OBJECTS:robot_unit_tests_sources>)
target_include_directories(cycle_cost PRIVATE ${robot_includes})
klopfdog_warnings(cycle_cost)
add_test(NAME mipsel.cycle_cost COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cycle_cost.sh $<TARGET_FILE:cycle_cost> 3 smoke)
set_tests_properties(mipsel.cycle_cost PROPERTIES LABELS "mipsel;benchmark"
                     PASS_REGULAR_EXPRESSION "per 32 ms update, camera 15 fps: [1-9][0-9]* instructions")
