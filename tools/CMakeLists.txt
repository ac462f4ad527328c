# The `klopfdog` command and its subcommands. Each subcommand is its own
# executable (klopfdog-NAME), so a process links only what it needs: the brain
# never loads the simulator's libraries.
function(klopfdog_command name)
  add_executable(klopfdog-${name} ${ARGN})
  klopfdog_warnings(klopfdog-${name})
  add_dependencies(klopfdog klopfdog-${name})
endfunction()

add_executable(klopfdog klopfdog.cpp)
target_compile_definitions(klopfdog PRIVATE KLOPFDOG_VERSION="${KLOPFDOG_VERSION}")
klopfdog_warnings(klopfdog)

add_library(klopfdog_cli STATIC cli/cli.cpp cli/terminal.cpp)
target_include_directories(klopfdog_cli PUBLIC cli)
klopfdog_warnings(klopfdog_cli)

# The robot calibration file's reader, for the commands that take one.
add_library(klopfdog_calibration_file STATIC calibration/calibration_file.cpp)
target_include_directories(klopfdog_calibration_file PUBLIC calibration)
target_link_libraries(klopfdog_calibration_file PUBLIC klopfdog_hal klopfdog_brain_config)
klopfdog_warnings(klopfdog_calibration_file)

klopfdog_command(protocol protocol/main.cpp)
target_link_libraries(klopfdog-protocol PRIVATE klopfdog_brain_config klopfdog_cli)

klopfdog_command(demo demo/main.cpp)
target_link_libraries(klopfdog-demo PRIVATE klopfdog_brain_config klopfdog_cli)
target_compile_definitions(klopfdog-demo PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

klopfdog_command(calibrate-ball calibrate_ball/main.cpp)
target_link_libraries(klopfdog-calibrate-ball PRIVATE klopfdog_vision klopfdog_cli)

klopfdog_command(sim sim/main.cpp)
target_link_libraries(klopfdog-sim PRIVATE klopfdog_calibration_file klopfdog_sim_body klopfdog_brain_config klopfdog_cli klopfdog::opencv)

klopfdog_command(brain brain/main.cpp)
target_link_libraries(klopfdog-brain PRIVATE klopfdog_brain_node klopfdog_brain_config klopfdog_cli)

klopfdog_command(body body/main.cpp body/ers7_backend.cpp body/camera_publisher.cpp)
target_link_libraries(klopfdog-body PRIVATE klopfdog_calibration_file klopfdog_bridge klopfdog_sim_body klopfdog_brain_config klopfdog_cli)
target_link_libraries(klopfdog-body PRIVATE klopfdog_ers7_link klopfdog::opencv)

klopfdog_command(ers7-emulator ers7_emulator/main.cpp)
# The emulator loads klopfdog's own memory stick (robot/openr: its Makefile through the host SDK)
# unless given another; it links the runtime the objects' .BIN files run on, not the objects.
target_link_libraries(klopfdog-ers7-emulator PRIVATE klopfdog_openr_host klopfdog_sim_openr_port klopfdog_sim_body
                                                     klopfdog_protocol klopfdog_cli klopfdog::opencv)
target_compile_definitions(klopfdog-ers7-emulator PRIVATE KLOPFDOG_OPENR_STICK="${KLOPFDOG_OPENR_STICK}")
add_dependencies(klopfdog-ers7-emulator openr-stick)

# The paper's study's commands (docs/study.md); the study itself is study/.

klopfdog_command(experiment experiment/main.cpp)
target_link_libraries(klopfdog-experiment PRIVATE klopfdog_study_sim klopfdog_brain_config klopfdog_cli)
target_compile_definitions(klopfdog-experiment PRIVATE KLOPFDOG_VERSION="${KLOPFDOG_VERSION}"
                           KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")

klopfdog_command(merge merge/main.cpp)
target_link_libraries(klopfdog-merge PRIVATE klopfdog_study klopfdog_cli)

klopfdog_command(teach teach/main.cpp teach/terminal_view.cpp)
target_link_libraries(klopfdog-teach PRIVATE klopfdog_study_sim klopfdog_brain_config klopfdog_cli
                      klopfdog::opencv)
target_compile_definitions(klopfdog-teach PRIVATE KLOPFDOG_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config"
                           KLOPFDOG_VERSION="${KLOPFDOG_VERSION}")

klopfdog_command(plot-brain plot_brain/main.cpp)
target_link_libraries(klopfdog-plot-brain PRIVATE klopfdog_bridge klopfdog_cli)
target_compile_definitions(klopfdog-plot-brain PRIVATE KLOPFDOG_PLOT_PYTHON="${KLOPFDOG_PLOT_PYTHON}"
                           KLOPFDOG_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/study/plots.py")

klopfdog_command(study-report study_report/main.cpp)
target_link_libraries(klopfdog-study-report PRIVATE klopfdog_study klopfdog_bridge klopfdog_cli)

# The experimenter's console for a study with people and a real or emulated dog: no
# simulator, only the bridge and the trial marks. teach --study shares its logic.
klopfdog_command(study-console study_console/main.cpp)
target_link_libraries(klopfdog-study-console PRIVATE klopfdog_study klopfdog_bridge klopfdog_cli)
target_compile_definitions(klopfdog-study-console PRIVATE KLOPFDOG_VERSION="${KLOPFDOG_VERSION}")
if(KLOPFDOG_WEB)
  add_subdirectory(web)
endif()
