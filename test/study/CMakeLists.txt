# The paper's task, its judge, virtual subjects and the study commands, on the real simulator.
klopfdog_gtest(test_study
  SOURCES test_judge.cpp test_training.cpp
  LIBS klopfdog_study_sim klopfdog_brain_config
  LABELS study)

# Minutes of simulated subjects (about 80 s): a statistical claim, on the code paths
# Training.* and study.over_lcm run under the sanitizers, so the asan preset leaves it out (label long).
klopfdog_gtest(test_study_long
  SOURCES test_finding_us.cpp
  LIBS klopfdog_study_sim klopfdog_brain_config
  LABELS study long)

# The experimenter's logic (study-console, teach --study) with a recording stand-in.
klopfdog_gtest(test_experimenter
  SOURCES test_experimenter.cpp test_trial_table.cpp
  LIBS klopfdog_study
  LABELS study)

# The commands end to end: CSV, plots and report agree with the trials; the same seed
# gives the same files whatever the number of workers; shards merged equal a single run.
add_test(NAME study.experiment
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment.sh $<TARGET_FILE:klopfdog> ${KLOPFDOG_PLOT_PYTHON}
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py)
set_tests_properties(study.experiment PROPERTIES LABELS "study;cli;long" TIMEOUT 300)

# klopfdog teach in tmux: keys, screen, the LCM log replayed through the brain, plot-brain.
add_test(NAME study.teach COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/teach.sh $<TARGET_FILE:klopfdog> ${CMAKE_SOURCE_DIR}/config)
set_tests_properties(study.teach PROPERTIES LABELS "study;cli" TIMEOUT 120)

# The same trials with the brain over LCM (klopfdog brain processes, lockstep): identical rows.
add_test(NAME study.over_lcm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/over_lcm.sh $<TARGET_FILE:klopfdog>)
set_tests_properties(study.over_lcm PROPERTIES LABELS "study;cli" TIMEOUT 180 FIXTURES_REQUIRED multicast_route)

# Study mode for people: teach --study marks trials in the log, study-report makes the report.
add_test(NAME study.study_mode COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_mode.sh $<TARGET_FILE:klopfdog>)
set_tests_properties(study.study_mode PROPERTIES LABELS "study;cli" TIMEOUT 120)

# The report's statistics against hand-worked values and a second method (scipy.stats),
# a power run on a tiny table, identical figures.json from the same table, report.html
# with every image inline (a few seconds).
add_test(NAME study.stats
         COMMAND ${KLOPFDOG_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_stats.py ${CMAKE_SOURCE_DIR}/study
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/stats_trials.csv)
set_tests_properties(study.stats PROPERTIES LABELS "study" TIMEOUT 120)

# klopfdog experiment --sweep on two values, two fast subjects (training only); shards
# merged point by point equal the single run.
add_test(NAME study.sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:klopfdog>)
set_tests_properties(study.sweep PROPERTIES LABELS "study;cli;long;sweep" TIMEOUT 300)

# klopfdog experiment killed (SIGKILL) mid-study and resumed: the trials of a run without
# interruption, byte for byte, without running the finished subjects again; --resume with
# other options refused, a half-written progress file, progress.log (about 20 s alone, 50 s beside other builds; 4 subjects,
# finding only: long, as the sanitizers would make it minutes).
add_test(NAME study.resume COMMAND ${KLOPFDOG_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/resume.py $<TARGET_FILE:klopfdog>)
set_tests_properties(study.resume PROPERTIES LABELS "study;cli;long" TIMEOUT 300)
