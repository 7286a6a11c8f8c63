tsm_add_test(design_robustness_bounds_test robustness_bounds_test.cc tsm::core)
tsm_add_test(design_inverse_design_test inverse_design_test.cc tsm::core)
tsm_add_test(design_settling_time_test settling_time_test.cc tsm::core)
tsm_add_test(design_disturbance_bound_test disturbance_bound_test.cc tsm::core)
