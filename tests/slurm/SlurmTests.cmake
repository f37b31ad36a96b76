# The private single-node Slurm cluster of tests/slurm/private-slurm.sh: a 4-task array job and a job that depends
# on it (label slurm; about 6 s; skipped when the Slurm daemons are missing or the host has only a loopback address;
# run alone, since the node offers every core).
add_test(NAME slurm_private_cluster_array
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run-with-private-slurm.sh ${CMAKE_CURRENT_BINARY_DIR}/slurm_cluster
                 bash ${CMAKE_CURRENT_LIST_DIR}/ArrayJobCheck.sh ${CMAKE_CURRENT_BINARY_DIR}/slurm_array_out)
set_tests_properties(slurm_private_cluster_array PROPERTIES
                     LABELS slurm TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
