# Scale-out paths of README's *Robustness studies*, run as users run them.
add_test(NAME scaleout_parallel_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_test.sh $<TARGET_FILE:tsm-tune>)
set_tests_properties(scaleout_parallel_test PROPERTIES SKIP_RETURN_CODE 77)
