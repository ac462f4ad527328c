# The LCM bridge between a body process and the remote brain (docs/bridge.md).
#
# Debian's liblcm-dev ships no CMake config; its lcm.pc needs libglib2.0-dev.
pkg_check_modules(KLOPFDOG_LCM IMPORTED_TARGET lcm)
if(NOT KLOPFDOG_LCM_FOUND)
  message(FATAL_ERROR "LCM (pkg-config lcm) not found: install the Debian packages liblcm-dev and libglib2.0-dev")
endif()
# The PyPI `lcm` package puts an lcm-gen shim on the PATH (~/.pyenv/shims) that may
# be another LCM version than the library we link, so Debian's comes first.
find_program(KLOPFDOG_LCM_GEN NAMES lcm-gen HINTS /usr/bin NO_DEFAULT_PATH)
find_program(KLOPFDOG_LCM_GEN NAMES lcm-gen)
if(NOT KLOPFDOG_LCM_GEN)
  message(FATAL_ERROR "lcm-gen not found: install the Debian package liblcm-bin")
endif()
find_file(KLOPFDOG_LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
find_package(Java 11 COMPONENTS Development)

set(KLOPFDOG_LCM_TYPES
  lcmt_sensor_sample lcmt_sensor_frame lcmt_action_command lcmt_action_event
  lcmt_stimulus_event lcmt_brain_state lcmt_trainer_command lcmt_heartbeat lcmt_link_health
  lcmt_brain_select lcmt_brain_installed lcmt_camera_image)
set(lcm_sources "")
set(cpp_outputs "")
set(java_outputs "")
set(python_outputs ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/python/klopfdog/__init__.py)
foreach(type ${KLOPFDOG_LCM_TYPES})
  list(APPEND lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/lcmtypes/${type}.lcm)
  list(APPEND cpp_outputs ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/cpp/klopfdog/${type}.hpp)
  list(APPEND java_outputs ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/java/klopfdog/${type}.java)
  list(APPEND python_outputs ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/python/klopfdog/${type}.py)
endforeach()

add_custom_command(
  OUTPUT ${cpp_outputs} ${java_outputs} ${python_outputs}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/python
  COMMAND ${KLOPFDOG_LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/cpp
          --java --jpath ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/java
          --python --ppath ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/python ${lcm_sources}
  DEPENDS ${lcm_sources}
  COMMENT "lcm-gen: klopfdog LCM types (C++, Java, Python)"
  VERBATIM)
add_custom_target(klopfdog_lcmtypes_generated DEPENDS ${cpp_outputs} ${python_outputs})

# The generated C++ is third-party code as far as warnings go: SYSTEM.
add_library(klopfdog_lcmtypes INTERFACE)
add_dependencies(klopfdog_lcmtypes klopfdog_lcmtypes_generated)
target_include_directories(klopfdog_lcmtypes SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/cpp
                           ${KLOPFDOG_LCM_INCLUDE_DIRS})
target_link_libraries(klopfdog_lcmtypes INTERFACE PkgConfig::KLOPFDOG_LCM)

# The Java types in one jar, for lcm-spy (tools/lcm-spy.sh).
if(Java_FOUND AND KLOPFDOG_LCM_JAR)
  set(types_jar ${CMAKE_BINARY_DIR}/share/java/klopfdog-lcmtypes.jar)
  set(class_dir ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes/classes)
  add_custom_command(
    OUTPUT ${types_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${class_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${class_dir} ${CMAKE_BINARY_DIR}/share/java
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -source 11 -target 11 -cp ${KLOPFDOG_LCM_JAR} -d ${class_dir} ${java_outputs}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${types_jar} -C ${class_dir} .
    DEPENDS ${java_outputs}
    COMMENT "javac + jar: klopfdog-lcmtypes.jar"
    VERBATIM)
  add_custom_target(klopfdog_lcmtypes_jar ALL DEPENDS ${types_jar})
else()
  message(WARNING "javac or /usr/share/java/lcm.jar not found: no klopfdog-lcmtypes.jar for lcm-spy "
                  "(install default-jdk-headless and liblcm-java)")
endif()
add_custom_target(klopfdog_lcmtypes_python ALL DEPENDS ${python_outputs})

add_library(klopfdog_bridge STATIC
  src/channels.cpp
  src/transport.cpp
  src/validate.cpp
  src/convert.cpp
  src/rate_limited_log.cpp
  src/body_link.cpp
  src/body_loop.cpp)
target_include_directories(klopfdog_bridge PUBLIC include)
target_link_libraries(klopfdog_bridge PUBLIC klopfdog_lcmtypes klopfdog_hal klopfdog_core)
klopfdog_warnings(klopfdog_bridge)

# The brain's side of the bridge: sensor frames in, brain state and commands out.
# Links the learning core only: no ODE, OSMesa or OpenCV.
add_library(klopfdog_brain_node STATIC src/brain_node.cpp src/brain_runner.cpp src/brain_service.cpp src/brain_replay.cpp
                                      src/study_brain.cpp)
target_link_libraries(klopfdog_brain_node PUBLIC klopfdog_bridge klopfdog_core)
klopfdog_warnings(klopfdog_brain_node)
