tsm_add_test(identify_zero_phase_filter_test zero_phase_filter_test.cc tsm::identify)
# support/random_chain.h includes orocos-kdl's headers (tsm::urdf carries their path).
tsm_add_test(identify_regressor_test regressor_test.cc tsm::identify tsm::urdf)
tsm_add_test(identify_identification_test identification_test.cc tsm::identify tsm::urdf)
tsm_add_test(identify_excitation_test excitation_test.cc tsm::identify tsm::urdf)
tsm_add_test(identify_covariance_test covariance_test.cc tsm::identify tsm::urdf)
tsm_test_optimised(identify_covariance_test)
