# libFuzzer on every reader of untrusted input (docs/bridge.md#fuzzing): the LCM
# messages a process receives, and the files a person hands klopfdog (a brain's
# configuration, a study-sets file, a conditioning protocol, a weights file).
include(${CMAKE_CURRENT_SOURCE_DIR}/libfuzzer.cmake)

set(src ${PROJECT_SOURCE_DIR})
file(GLOB_RECURSE fuzz_headers CONFIGURE_DEPENDS ${src}/core/include/*.hpp ${src}/bridge/include/*.hpp
     ${src}/robot/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
get_target_property(eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(TRANSFORM eigen_includes PREPEND -isystem)

# The readers of files: the learning core and its YAML reading.
set(core_sources
  ${src}/core/src/brain_config.cpp ${src}/core/src/csv.cpp ${src}/core/src/network.cpp
  ${src}/core/src/protocol.cpp ${src}/core/src/study_sets.cpp ${src}/core/src/weights_file.cpp
  ${src}/core/config/config_file.cpp ${src}/core/config/study_sets_file.cpp ${src}/core/config/yaml_reader.cpp)
set(core_flags -I${src}/core/include -I${CMAKE_CURRENT_SOURCE_DIR} ${eigen_includes}
               -DKLOPFDOG_CONFIG_DIR="${src}/config")
klopfdog_fuzz_objects(core_objects
  DIR ${CMAKE_CURRENT_BINARY_DIR}/core_objects
  SOURCES ${core_sources}
  FLAGS ${core_flags}
  DEPENDS ${fuzz_headers})
foreach(reader brain_config study_sets protocol_csv weights_file)
  klopfdog_fuzz_test(fuzz_${reader}
    TEST fuzz.${reader}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${reader}.cpp
    OBJECTS ${core_objects}
    FLAGS ${core_flags}
    LINK -lyaml-cpp
    DEPENDS ${fuzz_headers}
    SECONDS 10
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_${reader}
    LABELS fuzz core)
endforeach()

# Every LCM message type through the inbox's decode_checked (length walk, LCM's
# decode, validate), against the generated headers and liblcm.
set(lcm_types_dir ${CMAKE_BINARY_DIR}/bridge/lcmtypes/cpp)
set(lcm_flags -I${src}/bridge/include -I${src}/core/include -I${src}/robot/include -isystem ${lcm_types_dir})
foreach(dir IN LISTS KLOPFDOG_LCM_INCLUDE_DIRS)
  list(APPEND lcm_flags -isystem ${dir})
endforeach()
klopfdog_fuzz_test(fuzz_lcm_messages
  TEST fuzz.lcm_messages
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_lcm_messages.cpp ${src}/bridge/src/validate.cpp
          ${src}/robot/actions/actions.cpp ${src}/robot/motion/motion.cpp
  FLAGS ${lcm_flags}
  LINK ${KLOPFDOG_LCM_LDFLAGS}
  DEPENDS ${fuzz_headers} klopfdog_lcmtypes_generated
  SECONDS 12
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_lcm_messages
  LABELS fuzz bridge)
