tsm_add_test(common_random_test random_test.cc tsm::core)
tsm_add_test(common_fast_sine_test fast_sine_test.cc tsm::core)
tsm_add_test(common_thread_pool_test thread_pool_test.cc tsm::core)
