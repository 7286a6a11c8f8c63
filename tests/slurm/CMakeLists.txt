# README's Slurm job array on a single-node cluster the test starts and stops (root only).
add_test(NAME scaleout_slurm_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:tsm-tune>)
set_tests_properties(scaleout_slurm_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                     COST 26)  # seconds, mostly waiting: started first (tests/CMakeLists.txt)
