# Checkpoints of the shear-cell decks (restartevery N, resume FILE) and tools/sweep continuing
# from them: label checkpoint (and scene).  Small cells (NT 9: 90 discs, 3000 steps; the 3D
# deck 5 x 5 x 3), byte-for-byte comparisons only, never a time; everything under tests/tmp.
set(checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint)
# snapshots (dump image) are among the files compared: the GRAPHICS package from LAMMPS 2026 on
needs_for(checkpoint_needs dump_image.cpp)
needs_prefix(checkpoint_snap ${checkpoint_needs})
#   add_checkpoint_test(<name> SNAPSHOTS|PLAIN <script and arguments>)
function(add_checkpoint_test name kind)
  if(kind STREQUAL "SNAPSHOTS")
    set(prefix ${checkpoint_snap})
    set(packages "${checkpoint_snap_packages}")
  else()
    set(prefix)
    set(packages)
  endif()
  add_test(NAME ${name} COMMAND ${prefix} ${Python3_EXECUTABLE} ${ARGN})
  # a few seconds on a quiet 2-core machine; the timeout is for a hang, never for a slow machine
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${test_env}" LABELS "checkpoint;scene"
    TIMEOUT 1800)
  needs_skip(${name} "${packages}")
endfunction()

# restartevery 0 is the deck of before: the deck's setup plus one plain run, byte for byte;
# no restart file; one chunk the same; three chunks a real split
add_checkpoint_test(checkpoint_default SNAPSHOTS ${checkpoint}/test_checkpoint.py default --snapshots)
# an uninterrupted run in 3 chunks against runs resumed from each chunk end's restart file into
# outputs cut in a row past it (as a kill leaves them): every file byte for byte, 1 and 2 ranks
add_checkpoint_test(checkpoint_resume_np1 SNAPSHOTS ${checkpoint}/test_checkpoint.py resume --snapshots)
add_checkpoint_test(checkpoint_resume_np2 SNAPSHOTS ${checkpoint}/test_checkpoint.py resume --snapshots --np 2)
# one-sample blocks (every = outevery: the resumed run writes its first step again), random
# initial velocities, a last chunk shorter than the others (2500 steps in chunks of 1000)
add_checkpoint_test(checkpoint_resume_onesample PLAIN ${checkpoint}/test_checkpoint.py resume
  --var every 100 --var outevery 100 --var vnoise 0.01 --var steps 2500)
add_checkpoint_test(checkpoint_resume_3d SNAPSHOTS ${checkpoint}/test_checkpoint.py resume --deck 3d --snapshots)
add_checkpoint_test(checkpoint_errors PLAIN ${checkpoint}/test_checkpoint.py errors)
# each restart file's settings record: a resume with another setting of the cell (each in turn),
# a 3D file in the 2D deck and back, missing outputs or record: an error naming the setting and
# both values, and the run's files untouched; steps, restartevery, thermo may change
add_checkpoint_test(checkpoint_resume_settings PLAIN ${checkpoint}/test_checkpoint.py settings)
# tools/sweep killed with SIGKILL in the middle of a run (the sweep alone: its runs must die with
# it; or its whole process group, as a lost node), started again: the same files byte for byte
add_checkpoint_test(checkpoint_sweep_kill PLAIN ${checkpoint}/test_sweep_kill.py)
add_checkpoint_test(checkpoint_sweep_kill_group_np2 PLAIN ${checkpoint}/test_sweep_kill.py --group --np 2)
# the disorder options: a poured polydisperse packing settled under the load before the shear;
# chunks of 200 steps, so that runs resume inside the load ramp's first 500 steps too (a resumed
# run settles no more and takes the full load, as the settled run did)
add_checkpoint_test(checkpoint_resume_poured PLAIN ${checkpoint}/test_checkpoint.py resume
  --var packing poured --var poly 0.1 --var settle 500 --var restartevery 200 --var steps 1000)
# tools/sweep --longer: a poured cell's run of 600 steps continued to 1200 from its restart file
# ends byte for byte as the run of 1200 steps, without a second pour or settle; more steps
# without --longer, fewer steps, and a run without restart files are refused
add_checkpoint_test(checkpoint_sweep_longer PLAIN ${checkpoint}/test_sweep_longer.py)
# savecell 1 / fromcell FILE: a poured cell's poured and settled stages saved; runs from them end
# byte for byte as the run that wrote them, as the full run at another vfr (and wallfreeze, norot,
# wallspin ...: settled) or p (poured), and resume; a setting the stage fixes, a saved cell to
# resume, a shear's file to fromcell refused
add_checkpoint_test(checkpoint_savecell PLAIN ${checkpoint}/test_savecell.py)
add_checkpoint_test(checkpoint_savecell_np2 PLAIN ${checkpoint}/test_savecell.py --np 2)
add_checkpoint_test(checkpoint_savecell_3d PLAIN ${checkpoint}/test_savecell.py --deck 3d)
# tools/sweep and a damaged restart file (4 kB in its middle overwritten, markers intact): a
# finished sweep set back to its last chunk end; the newest file with a checksum that differs,
# without a checksum (LAMMPS cannot read it: the resume fails, the older file is taken), both
# damaged (step 0): every output and restart file byte for byte as the uninterrupted sweep
add_checkpoint_test(checkpoint_sweep_damaged PLAIN ${checkpoint}/test_sweep_damaged.py)
add_checkpoint_test(checkpoint_sweep_damaged_np2 PLAIN ${checkpoint}/test_sweep_damaged.py --np 2)
