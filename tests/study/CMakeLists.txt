tsm_add_test(study_spec_simulation_test spec_simulation_test.cc tsm::study)
tsm_add_test(study_convergence_check_test convergence_check_test.cc tsm::study)
tsm_add_test(study_robust_study_test robust_study_test.cc tsm::app)
tsm_add_test(study_study_config_test study_config_test.cc tsm::study)
# paper_study_test.cc runs in report_paper_report_test (tests/report), with the report's test.
tsm_add_test(study_engine_cross_check_test engine_cross_check_test.cc tsm::study)
tsm_add_test(study_rate_sweep_test rate_sweep_test.cc tsm::study)
tsm_add_test(study_spec_analysis_test spec_analysis_test.cc tsm::study)
tsm_add_test(study_stiff_law_convergence_test stiff_law_convergence_test.cc tsm::study)
tsm_add_test(study_identification_from_simulation_test identification_from_simulation_test.cc tsm::report)
# Their loops (an implicit integrator, identifications) would take minutes at -O1 under the sanitizers.
tsm_sanitized_at_O2(study_stiff_law_convergence_test study_identification_from_simulation_test)
