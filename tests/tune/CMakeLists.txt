tsm_add_test(tune_parameterization_test parameterization_test.cc tsm::tune)
tsm_add_test(tune_optimiser_stages_test optimiser_stages_test.cc tsm::tune)
tsm_add_test(tune_feasibility_test feasibility_test.cc tsm::app)
tsm_add_test(tune_tuner_test tuner_test.cc tsm::app)
