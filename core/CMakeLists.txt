# The learning core: Klopf neurons, the action-selection unit, step timing,
# weights on disk and conditioning protocols. Depends on Eigen only.
add_library(klopfdog_core
  src/brain_config.cpp
  src/csv.cpp
  src/network.cpp
  src/period_sampler.cpp
  src/protocol.cpp
  src/study_sets.cpp
  src/weights_file.cpp)
target_include_directories(klopfdog_core PUBLIC include)
target_link_libraries(klopfdog_core PUBLIC Eigen3::Eigen)
if(KLOPFDOG_EIGEN_NO_MALLOC)
  target_compile_definitions(klopfdog_core PUBLIC EIGEN_RUNTIME_NO_MALLOC)
endif()
klopfdog_warnings(klopfdog_core)

# Reading a brain's YAML description is kept apart so the core itself stays Eigen-only.
add_library(klopfdog_brain_config config/config_file.cpp config/study_sets_file.cpp config/yaml_reader.cpp)
target_link_libraries(klopfdog_brain_config PUBLIC klopfdog_core yaml-cpp)
klopfdog_warnings(klopfdog_brain_config)
