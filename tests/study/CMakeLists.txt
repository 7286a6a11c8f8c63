tsm_add_test(study_spec_simulation_test spec_simulation_test.cc tsm::study)
tsm_add_test(study_convergence_check_test convergence_check_test.cc tsm::study)
tsm_add_test(study_robust_study_test robust_study_test.cc tsm::app)
tsm_add_test(study_study_config_test study_config_test.cc tsm::study)
