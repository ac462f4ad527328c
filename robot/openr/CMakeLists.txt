# klopfdog's on-robot OPEN-R objects, built here against the host stand-in
# (robot/openr_host); robot/openr/Makefile builds the same sources with Sony's SDK, or with
# the host SDK for the emulator's memory stick (below).

# What the body object keeps apart from OPEN-R: the link's mailbox and camera copy, the link
# settings and the safety rules. Plain C++98, so the robot-only build (preset mipsel) builds
# and tests it for the dog's CPU too.
add_library(klopfdog_openr_link STATIC link.cpp link_config.cpp safety.cpp)
target_include_directories(klopfdog_openr_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(klopfdog_openr_link PUBLIC klopfdog_protocol klopfdog_motion)
klopfdog_cxx98(klopfdog_openr_link)
if(KLOPFDOG_ROBOT_ONLY)
  return()
endif()

# The host SDK's stubgen2 writes def.h, entry.h and the stub, as it does for the Makefile.
set(KLOPFBODY_STUB_DIR ${CMAKE_CURRENT_BINARY_DIR}/openr_stub)
set(KLOPFBODY_STUB ${KLOPFBODY_STUB_DIR}/KlopfBodyStub.cc)
file(MAKE_DIRECTORY ${KLOPFBODY_STUB_DIR})
add_custom_command(
  OUTPUT ${KLOPFBODY_STUB} ${KLOPFBODY_STUB_DIR}/KlopfBodyStub.h ${KLOPFBODY_STUB_DIR}/def.h
         ${KLOPFBODY_STUB_DIR}/entry.h
  COMMAND klopfdog_stubgen2 ${CMAKE_CURRENT_SOURCE_DIR}/stub.cfg
  WORKING_DIRECTORY ${KLOPFBODY_STUB_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stub.cfg klopfdog_stubgen2
  COMMENT "stubgen2 robot/openr/stub.cfg"
  VERBATIM)

add_library(klopfdog_openr_objects STATIC KlopfBody.cc ant_link.cpp ${KLOPFBODY_STUB})
target_include_directories(klopfdog_openr_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${KLOPFBODY_STUB_DIR})
target_link_libraries(klopfdog_openr_objects PUBLIC klopfdog_openr_host klopfdog_openr_link klopfdog_actions
                                                    klopfdog_protocol)
target_compile_definitions(klopfdog_openr_objects PUBLIC
  KLOPFDOG_OPENR_CONF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/MS/OPEN-R/MW/CONF")
klopfdog_cxx98(klopfdog_openr_objects)

# klopfdog's own memory stick for the emulator: this directory's Makefile, run through the
# host SDK out of the source tree (in ${CMAKE_CURRENT_BINARY_DIR}/makefile-build), installs
# KLOPFBDY.BIN and POWERMON.BIN (gzipped) and the CONF files into ${CMAKE_BINARY_DIR}/openr-stick.
find_program(KLOPFDOG_GNU_MAKE NAMES gmake make REQUIRED)
set(KLOPFDOG_OPENR_STICK ${CMAKE_BINARY_DIR}/openr-stick CACHE INTERNAL "klopfdog's own memory stick")
file(GLOB_RECURSE stick_inputs CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.cfg ${CMAKE_CURRENT_SOURCE_DIR}/*.ocf
  ${CMAKE_CURRENT_SOURCE_DIR}/*Makefile ${CMAKE_CURRENT_SOURCE_DIR}/MS/*
  ${PROJECT_SOURCE_DIR}/robot/motion/*.cpp ${PROJECT_SOURCE_DIR}/robot/actions/*.cpp
  ${PROJECT_SOURCE_DIR}/robot/protocol/*.cpp ${PROJECT_SOURCE_DIR}/robot/protocol/*.hpp
  ${PROJECT_SOURCE_DIR}/robot/include/*.hpp ${PROJECT_SOURCE_DIR}/robot/openr_host/include/*.h
  ${PROJECT_SOURCE_DIR}/robot/openr_host/include/*.hpp)
set(stick_bin ${KLOPFDOG_OPENR_STICK}/OPEN-R/MW/OBJS/KLOPFBDY.BIN ${KLOPFDOG_OPENR_STICK}/OPEN-R/MW/OBJS/POWERMON.BIN)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/makefile-build)
add_custom_command(
  OUTPUT ${stick_bin}
  COMMAND ${KLOPFDOG_GNU_MAKE} -s -C ${CMAKE_CURRENT_BINARY_DIR}/makefile-build -f ${CMAKE_CURRENT_SOURCE_DIR}/Makefile
          OPENRSDK_ROOT=${KLOPFDOG_OPENR_SDK} INSTALLDIR=${KLOPFDOG_OPENR_STICK} install
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Makefile ${CMAKE_CURRENT_SOURCE_DIR}/stub.cfg
          ${CMAKE_CURRENT_SOURCE_DIR}/KlopfBody.ocf ${stick_inputs} openr-host-sdk klopfdog_stubgen2
          klopfdog_openr_host
  COMMENT "make -f robot/openr/Makefile install: klopfdog's memory stick in openr-stick/"
  VERBATIM)
add_custom_target(openr-stick ALL DEPENDS ${stick_bin})
