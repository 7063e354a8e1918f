# The job scripts of slurm/ on a real one-node SLURM started by the test (munged, slurmctld,
# slurmd; tests/slurm/one_node_slurm.sh): a small case, a three-task sweep array with its
# collecting job, a restart chain that must resume at least twice. About a minute on 2 cores;
# skipped (exit 77, with the reason) only where the daemons cannot start.
add_test(NAME slurm-jobs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_jobs.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mpslosh>
                 ${PROJECT_BINARY_DIR}/slurm-test)
set_tests_properties(slurm-jobs PROPERTIES LABELS slurm PROCESSORS 2 RUN_SERIAL TRUE TIMEOUT 600 SKIP_RETURN_CODE 77)
