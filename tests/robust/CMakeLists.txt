tsm_add_test(robust_statistics_test statistics_test.cc tsm::robust)
tsm_add_test(robust_sampling_test sampling_test.cc tsm::robust)
