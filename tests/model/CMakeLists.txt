tsm_add_test(model_hong2002_two_link_test hong2002_two_link_test.cc tsm::core)
tsm_add_test(model_planar_2r_test planar_2r_test.cc tsm::core)
tsm_add_test(model_torque_limit_test torque_limit_test.cc tsm::core)
tsm_add_test(model_small_spd_solve_test small_spd_solve_test.cc tsm::core)
