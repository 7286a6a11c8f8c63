# CLI tests run the tsm-tune executable, whose path they get as TSM_TUNE_EXE.
tsm_add_test(cli_bad_input_test bad_input_test.cc tsm::app)
target_compile_definitions(cli_bad_input_test PRIVATE TSM_TUNE_EXE="$<TARGET_FILE:tsm-tune>")
add_dependencies(cli_bad_input_test tsm-tune)

tsm_add_test(cli_analyze_test analyze_test.cc tsm::app)
target_compile_definitions(cli_analyze_test PRIVATE TSM_TUNE_EXE="$<TARGET_FILE:tsm-tune>")
add_dependencies(cli_analyze_test tsm-tune)

tsm_add_test(cli_simulate_test simulate_test.cc tsm::app)
target_compile_definitions(cli_simulate_test PRIVATE TSM_TUNE_EXE="$<TARGET_FILE:tsm-tune>")
add_dependencies(cli_simulate_test tsm-tune)

tsm_add_test(cli_main_test main_test.cc tsm::app)
target_compile_definitions(cli_main_test PRIVATE TSM_TUNE_EXE="$<TARGET_FILE:tsm-tune>")
add_dependencies(cli_main_test tsm-tune)
