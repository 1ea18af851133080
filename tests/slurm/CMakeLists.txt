# scripts/slurm on a real one-node SLURM started by the test (needs root and slurm-wlm, munge;
# skipped otherwise).
add_test(NAME slurm_chain
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_chain PROPERTIES LABELS "slurm" TIMEOUT 900 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
