tsm_add_test(io_atomic_file_test atomic_file_test.cc tsm::io)
tsm_add_test(io_trajectory_csv_test trajectory_csv_test.cc tsm::io)
tsm_add_test(io_robust_checkpoint_test robust_checkpoint_test.cc tsm::io)
tsm_add_test(io_log_csv_test log_csv_test.cc tsm::io)
