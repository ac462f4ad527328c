# Benchmarks measure; they assert nothing about speed. Each also runs once, briefly,
# as a test, so that it cannot rot unnoticed.
function(klopfdog_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  klopfdog_warnings(${name})
  add_test(NAME ${name}.smoke COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(${name}.smoke PROPERTIES LABELS benchmark)
endfunction()

klopfdog_benchmark(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE klopfdog_core)
target_include_directories(bench_core PRIVATE ${CMAKE_SOURCE_DIR}/test/core)

klopfdog_benchmark(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE klopfdog_vision klopfdog_sim_camera)

klopfdog_benchmark(bench_sim_physics bench_sim_physics.cpp)
target_link_libraries(bench_sim_physics PRIVATE klopfdog_sim_world klopfdog_motion)

klopfdog_benchmark(bench_sim_body bench_sim_body.cpp)
target_link_libraries(bench_sim_body PRIVATE klopfdog_sim_body)

klopfdog_benchmark(bench_bridge_roundtrip bench_bridge_roundtrip.cpp)
target_link_libraries(bench_bridge_roundtrip PRIVATE klopfdog_bridge)
target_compile_definitions(bench_bridge_roundtrip PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
add_dependencies(bench_bridge_roundtrip klopfdog-brain)
set_tests_properties(bench_bridge_roundtrip.smoke PROPERTIES FIXTURES_REQUIRED multicast_route)

klopfdog_benchmark(bench_study_brain bench_study_brain.cpp)
target_link_libraries(bench_study_brain PRIVATE klopfdog_brain_node klopfdog_brain_config)
target_compile_definitions(bench_study_brain PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
set_tests_properties(bench_study_brain.smoke PROPERTIES FIXTURES_REQUIRED multicast_route)

klopfdog_benchmark(bench_round_trip bench_round_trip.cpp)
target_link_libraries(bench_round_trip PRIVATE klopfdog_ers7_link)
target_compile_definitions(bench_round_trip PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
add_dependencies(bench_round_trip klopfdog-brain klopfdog-body klopfdog-ers7-emulator)
set_tests_properties(bench_round_trip.smoke PROPERTIES FIXTURES_REQUIRED multicast_route LABELS "benchmark;ers7;body")
# The same chain with a SCHED_IDLE spinner on each core (--keep-cores-awake, docs/protocol.md).
add_test(NAME bench_round_trip.smoke_cores_awake
         COMMAND bench_round_trip --keep-cores-awake --seconds 3 --benchmark_filter=Full --benchmark_min_time=0.01)
set_tests_properties(bench_round_trip.smoke_cores_awake PROPERTIES FIXTURES_REQUIRED multicast_route
                                                                   LABELS "benchmark;ers7;body")

# Not a google benchmark: a whole study's rate and its time split (docs/study.md#throughput).
add_executable(bench_study_throughput bench_study_throughput.cpp)
klopfdog_warnings(bench_study_throughput)
target_link_libraries(bench_study_throughput PRIVATE klopfdog_study_sim klopfdog_motion)
target_compile_definitions(bench_study_throughput PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
                                                          KLOPFDOG_VERSION="${KLOPFDOG_VERSION}")
add_test(NAME bench_study_throughput.smoke COMMAND bench_study_throughput --subjects 1 --jobs 1 --split-subjects 1)
set_tests_properties(bench_study_throughput.smoke PROPERTIES LABELS benchmark)
add_test(NAME bench_study_scaling.smoke
         COMMAND ${KLOPFDOG_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/study_scaling.py --bench $<TARGET_FILE:bench_study_throughput>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/scaling-smoke --counts 1,2 --jobs 2)
set_tests_properties(bench_study_scaling.smoke PROPERTIES LABELS benchmark)

# klopfdog web: sessions at once with their picture rate and pace, and the press and US
# latencies (docs/web.md). The smoke run: two clients, a few presses; figures printed only.
if(KLOPFDOG_WEB)
  add_test(NAME bench_web.smoke
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_web.py --smoke
                   --out ${CMAKE_CURRENT_BINARY_DIR}/web-smoke --lcm-port 7796)
  set_tests_properties(bench_web.smoke PROPERTIES LABELS benchmark TIMEOUT 180 FIXTURES_REQUIRED multicast_route
                       ENVIRONMENT "KLOPFDOG_BIN_DIR=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1")
endif()
