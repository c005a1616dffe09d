# examples/shearcell/slurm.sh under a real, private one-node Slurm (tests/slurm/local_slurm.py):
# label slurm.  Skips with the reason where Slurm cannot be started (not installed, not root),
# and where LAMMPS lacks the package of dump image (the snapshots are among the files compared:
# GRAPHICS from LAMMPS 2026 on).  About 4 min on a quiet 2-core machine (the chain's jobs and
# the uninterrupted reference run side by side); the timeout is for a hang.
needs_for(slurm_needs dump_image.cpp)
needs_prefix(slurm_snap ${slurm_needs})
add_test(NAME slurm_chain_outlives_time_limit
  COMMAND ${slurm_snap} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_chain.py)
set_tests_properties(slurm_chain_outlives_time_limit PROPERTIES ENVIRONMENT "${test_env}"
  LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 5400)
# slurm.sh outside Slurm with its default SNAPEVERY on a LAMMPS without dump image (DUMPIMAGE=off
# stands in for one built without GRAPHICS) and with the deck's own detection: the run ends,
# snapshots left out with one note, or written where dump image is there.  Seconds.
add_test(NAME slurm_script_without_dump_image
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm_script.py)
set_tests_properties(slurm_script_without_dump_image PROPERTIES ENVIRONMENT "${test_env}"
  LABELS slurm TIMEOUT 1800)
