# scripts/slurm on a real one-node SLURM started by the tests (one_node_cluster.sh; needs root
# and slurm-wlm, munge; skipped otherwise). One SLURM at a time: the daemons' ports are fixed.
add_test(NAME slurm_chain
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_chain PROPERTIES LABELS "slurm" TIMEOUT 900 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
# train.sbatch: warned, requeued and resumed to an uninterrupted run's weights; cancelled
if(TARGET train-forecaster)
  add_test(NAME slurm_train
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_test.sh ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_train PROPERTIES LABELS "slurm" TIMEOUT 300 SKIP_RETURN_CODE 77
                       RUN_SERIAL TRUE)
endif()
