# The committed results (the seed sweeps, the gains files, the reports whose
# inputs are in the repository) derived again from the code. Three CTest
# entries of one executable, by test suite: CommittedResultsTest runs in
# every build (3 s in Release, 25 s under the sanitizers);
# CommittedResultsReleaseTest, which tunes and searches again (a paper-task
# seed of its sweep, the paper's falsification, the arms' robustness
# studies; 20 s), and its planar seed of the planar sweep (20 s) run in
# Release builds only: under the sanitizers they would take several minutes
# of the test command's budget (ctest -L release_only runs them).
tsm_add_test(repro_committed_results_test committed_results_test.cc tsm::app)
set_tests_properties(repro_committed_results_test PROPERTIES
                     ENVIRONMENT GTEST_FILTER=CommittedResultsTest.* COST 3)
add_test(NAME repro_committed_results_release
         COMMAND repro_committed_results_test
                 --gtest_filter=CommittedResultsReleaseTest.*-*.PlanarSweepRowRetunes)
add_test(NAME repro_committed_planar_sweep_row
         COMMAND repro_committed_results_test
                 --gtest_filter=CommittedResultsReleaseTest.PlanarSweepRowRetunes)
set_tests_properties(repro_committed_results_release PROPERTIES
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS release_only COST 20)
set_tests_properties(repro_committed_planar_sweep_row PROPERTIES
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS release_only COST 20)
if(TSM_SANITIZERS OR TSM_FUZZ)
  set_tests_properties(repro_committed_results_release repro_committed_planar_sweep_row
                       PROPERTIES DISABLED TRUE)
endif()
