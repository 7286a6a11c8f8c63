tsm_add_test(common_random_test random_test.cc tsm::core)
