# The paper's study (docs/study.md): virtual subjects, the two phases, the task's judge, the
# experimenter's marks, trial tables, reports and session logs. It sits above core, robot
# and bridge, and needs no simulator: the dog a trial runs on is an Arena, and only the
# arenas below (study/sim) bring in the simulated dog, for `experiment` and `teach`.
# `study-report` and `study-console` link klopfdog_study alone: no ODE, no OSMesa.
# The study's plots (and plot-brain's) need
# matplotlib, its statistics SciPy; Debian's /usr/bin/python3 has both (python3-matplotlib,
# python3-scipy), while a python3 found first on PATH (pyenv, a venv) often does not, so
# take the first that imports them.
find_program(KLOPFDOG_PATH_PYTHON3 python3)
set(KLOPFDOG_PLOT_PYTHON "")
foreach(candidate /usr/bin/python3 ${KLOPFDOG_PATH_PYTHON3})
  if(NOT KLOPFDOG_PLOT_PYTHON AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import matplotlib, scipy.special, scipy.stats" RESULT_VARIABLE no_plot_modules OUTPUT_QUIET ERROR_QUIET)
    if(no_plot_modules EQUAL 0)
      set(KLOPFDOG_PLOT_PYTHON ${candidate})
    endif()
  endif()
endforeach()
set(KLOPFDOG_PLOT_PYTHON "${KLOPFDOG_PLOT_PYTHON}" CACHE INTERNAL "a python3 with matplotlib and SciPy, for the study's plots and statistics")
if(NOT KLOPFDOG_PLOT_PYTHON)
  message(WARNING "no python3 with matplotlib and SciPy: klopfdog experiment cannot draw plots (install python3-matplotlib python3-scipy)")
endif()

add_library(klopfdog_study STATIC
  src/arena.cpp src/judge.cpp src/subject.cpp src/phases.cpp src/study.cpp src/report.cpp src/trace.cpp
  src/trial_table.cpp src/study_marks.cpp src/experimenter.cpp src/session_log.cpp src/outputs.cpp
  src/in_process_study.cpp)
target_include_directories(klopfdog_study PUBLIC include)
target_link_libraries(klopfdog_study PUBLIC klopfdog_core klopfdog_hal klopfdog_bridge
                      PRIVATE klopfdog_brain_config)
target_compile_definitions(klopfdog_study PRIVATE KLOPFDOG_PLOT_PYTHON="${KLOPFDOG_PLOT_PYTHON}"
                           KLOPFDOG_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plots.py")
klopfdog_warnings(klopfdog_study)

# The simulated dog as a trial's arena: in process with the brain runner, or on the LCM
# channels with the body loop and a `klopfdog brain` process.
add_library(klopfdog_study_sim STATIC sim/sim_arena.cpp sim/bridge_arena.cpp sim/simulated_hands.cpp)
target_link_libraries(klopfdog_study_sim PUBLIC klopfdog_study klopfdog_sim_body
                      PRIVATE klopfdog_brain_node klopfdog_bridge klopfdog_brain_config yaml-cpp)
klopfdog_warnings(klopfdog_study_sim)
