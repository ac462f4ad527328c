# A study on a real single-node Slurm started by the test (as root, as CI runs it):
# the shipped sbatch scripts, sharded by the array, merged by a dependent job.
add_test(NAME slurm.study COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study.sh $<TARGET_FILE:klopfdog>
                                  ${CMAKE_SOURCE_DIR}/tools/slurm)
set_tests_properties(slurm.study PROPERTIES LABELS "slurm;study" TIMEOUT 900)
# klopfdog merge refuses shards that are not one whole study (exit 2, saying why).
add_test(NAME study.merge_refusals COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/merge_refusals.sh $<TARGET_FILE:klopfdog>)
set_tests_properties(study.merge_refusals PROPERTIES LABELS study)
