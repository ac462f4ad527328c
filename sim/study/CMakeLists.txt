# The paper's task, its judge, virtual subjects and the experiments (docs/study.md).
# Sessions are recorded as LCM logs with the brain's messages from bridge::BrainNode
# (session_log.cpp), and trials can run with their brain over LCM (bridge_arena.cpp),
# hence the bridge.

# The trial table and the experimenter's marks need no simulator: the console for a
# real dog (klopfdog study-console) uses them alone.
add_library(klopfdog_study_table STATIC trial_table.cpp study_marks.cpp)
target_include_directories(klopfdog_study_table PUBLIC ${CMAKE_SOURCE_DIR}/sim/include)
klopfdog_warnings(klopfdog_study_table)

add_library(klopfdog_study STATIC arena.cpp sim_arena.cpp judge.cpp subject.cpp phases.cpp study.cpp
                                  report.cpp trace.cpp session_log.cpp bridge_arena.cpp)
target_include_directories(klopfdog_study PUBLIC ${CMAKE_SOURCE_DIR}/sim/include)
target_link_libraries(klopfdog_study PUBLIC klopfdog_study_table klopfdog_sim_body klopfdog_core
                      PRIVATE klopfdog_brain_config klopfdog_brain_node klopfdog_bridge)
klopfdog_warnings(klopfdog_study)
