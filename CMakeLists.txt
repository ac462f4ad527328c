cmake_minimum_required(VERSION 3.25)
project(klopfdog VERSION 0.1.0 LANGUAGES C CXX)

# Every dependency comes from a Debian bookworm package; nothing is fetched at build time.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(KLOPFDOG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KLOPFDOG_EIGEN_NO_MALLOC "Make Eigen abort on any allocation inside a no-malloc region" OFF)
# The sanitizer build leaves out what it would only repeat: the fuzz binaries carry ASan
# and UBSan of their own, and a benchmark's figures mean nothing under a sanitizer.
option(KLOPFDOG_FUZZ "Build the libFuzzer targets (clang) and their tests" ON)
option(KLOPFDOG_BENCHMARKS "Build the benchmarks and their smoke tests" ON)
# The sanitizer build leaves out the web study too: Boost.Beast's templates take four
# minutes to compile under the sanitizers, more than CI's budget has room for.
option(KLOPFDOG_WEB "Build klopfdog web (the study online) and its tests" ON)
# The robot's own build (preset mipsel): only the code that runs on the dog and its unit
# tests, cross-compiled for the dog's CPU and run under qemu (test/robot_cpu).
option(KLOPFDOG_ROBOT_ONLY "Build only the on-robot libraries and their unit tests" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(KlopfdogBuild)
enable_testing()

if(KLOPFDOG_ROBOT_ONLY)
  add_subdirectory(robot/motion)
  add_subdirectory(robot/actions)
  add_subdirectory(robot/protocol)
  add_subdirectory(robot/openr)
  add_subdirectory(test/robot_cpu)
  return()
endif()

include(KlopfdogDependencies)

add_subdirectory(core)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(bridge)
add_subdirectory(study)
add_subdirectory(tools)
add_subdirectory(test)
