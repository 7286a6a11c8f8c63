tsm_add_test(control_sliding_surface_test sliding_surface_test.cc tsm::core)
tsm_add_test(control_reaching_laws_test reaching_laws_test.cc tsm::core)
tsm_add_test(control_tsm_controller_test tsm_controller_test.cc tsm::core)
tsm_add_test(control_law_registry_test law_registry_test.cc tsm::core)
