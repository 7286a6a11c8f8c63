# The committed results (the seed sweeps, the gains files, the reports whose
# inputs are in the repository) re-derived from the code.
tsm_add_test(repro_committed_results_test committed_results_test.cc tsm::app)
set_tests_properties(repro_committed_results_test PROPERTIES COST 15)
# One row of the planar task's seed sweep tuned again: about 23 s in Release,
# several times that under the sanitizers, so in Release builds only.
add_test(NAME repro_committed_planar_sweep_row
         COMMAND repro_committed_results_test
                 --gtest_filter=CommittedResultsTest.PlanarSweepRowRetunes)
set_tests_properties(repro_committed_planar_sweep_row PROPERTIES
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} ENVIRONMENT TSM_PLANAR_SWEEP_ROW=1
                     LABELS release_only COST 23)
if(TSM_SANITIZERS OR TSM_FUZZ)
  set_tests_properties(repro_committed_planar_sweep_row PROPERTIES DISABLED TRUE)
endif()
