# examples/shearcell/slurm.sh under a real, private one-node Slurm (tests/slurm/local_slurm.py):
# label slurm.  Skips with the reason where Slurm cannot be started (not installed, not root).
# About 4 min on a quiet 2-core machine (the chain's jobs and the uninterrupted reference run
# side by side); the timeout is for a hang.
add_test(NAME slurm_chain_outlives_time_limit
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_chain.py)
set_tests_properties(slurm_chain_outlives_time_limit PROPERTIES ENVIRONMENT "${test_env}"
  LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 5400)
