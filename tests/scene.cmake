# The paper's shear cell (examples/shearcell) and its analysis (tools/stickslip.py): label scene
set(scene ${CMAKE_CURRENT_SOURCE_DIR}/scene)

# the analysis on synthetic sawtooth, ringing, noise and friction-law signals; ensembles over
# seeds (mean, standard error, per-seed values), the power-law fit and the figures' error bars
add_test(NAME scene_stickslip_synthetic COMMAND ${Python3_EXECUTABLE} ${scene}/test_stickslip.py -v)
set_tests_properties(scene_stickslip_synthetic PROPERTIES ENVIRONMENT "${test_env}" LABELS scene)

# tools/sweep on two tiny cells: every run once, a finished run skipped, an unfinished one rerun
add_test(NAME scene_sweep_resume COMMAND ${Python3_EXECUTABLE} ${scene}/test_sweep.py -v)
set_tests_properties(scene_sweep_resume PROPERTIES ENVIRONMENT "${test_env}" LABELS scene)

# 240 discs (15 rows of 15 on a wall of 15) at p = 1e4, v_fr = 0.5, on 2 ranks: stick-slip
# with the critical stress of the 729-disc cell (size independent, 1.27e5), a period of one
# lattice spacing over v_fr (2r / v_fr = 4) and the load carried by the wall (mean normal = p)
add_test(NAME scene_shearcell_stickslip COMMAND ${Python3_EXECUTABLE} ${scene}/check_shearcell.py
  --np 2 --var NT 15 --var steps 120000 --var outevery 50
  --expect events 3 10 --expect critical 1.15e5 1.40e5 --expect period 3.8 4.2
  --expect normal_mean 9.5e3 1.05e4)
# 3 s on a quiet 2-core machine, 230 s under a competing load (doc/testing.md): the timeout is
# for a hang, never for a slow machine
set_tests_properties(scene_shearcell_stickslip PROPERTIES ENVIRONMENT "${test_env}" LABELS scene
  TIMEOUT 1800)

# the 3D cell (9 x 9 rows, 4 deep, 360 spheres): the same stick-slip, with the per-area critical
# stress about the 2D per-length one over 2r (6.6e4) and one lattice hop per cycle
add_test(NAME scene_shearcell3d_stickslip COMMAND ${Python3_EXECUTABLE} ${scene}/check_shearcell.py
  --var dim 3 --var NT 9 --var NZ 4 --var steps 80000 --var outevery 50
  --expect events 2 10 --expect critical 5.5e4 7.5e4 --expect period 3.8 4.2
  --expect normal_mean 9.5e3 1.05e4)
set_tests_properties(scene_shearcell3d_stickslip PROPERTIES ENVIRONMENT "${test_env}" LABELS scene
  TIMEOUT 1800)

# the time unit stretched by tau = 1/sqrt(10): kn x 10, gamman and gammas x sqrt(10), p x 10, vfr x
# sqrt(10), dt and ramp / sqrt(10) give the same run (wall.dat's time x tau, stresses x 10, bulk vx
# x sqrt(10)) to its 6 printed digits, 2D and 3D, through the first slip: a stiffer spring is a
# slower shear at a lower p / kn (doc/disorder.md)
add_test(NAME scene_shearcell_similarity COMMAND ${Python3_EXECUTABLE} ${scene}/check_similarity.py
  --var steps 30000)
add_test(NAME scene_shearcell3d_similarity COMMAND ${Python3_EXECUTABLE} ${scene}/check_similarity.py
  --deck 3d --var steps 30000)
set_tests_properties(scene_shearcell_similarity scene_shearcell3d_similarity PROPERTIES
  ENVIRONMENT "${test_env}" LABELS scene TIMEOUT 1800)

# the deck's other branches start and run: 3D variant, rotating top row, every term off but kn,
# rows' velocity, and snapshots (dump image: the GRAPHICS package from LAMMPS 2026 on)
add_deck_test(scene_shearcell3d_smoke ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell3d
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var NT 7 --var NZ 3 --var steps 2000 --var thermo 1000
  --expect "Created 168 atoms" --expect "^\\s+2000\\s+0.2\\s+168\\s")
needs_for(dump_image dump_image.cpp)
add_deck_test(scene_shearcell_snapshots ${dump_image} ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var NT 7 --var steps 2000 --var thermo 1000 --var snapevery 1000 --var out cell
  --expect "^\\s+2000\\s+0.2\\s+56\\s" --expect-files "cell.*.png" 3 --reject "^NOTE: in.shearcell: snapevery")
# without dump image (dumpimage off stands in for a LAMMPS built without GRAPHICS) the deck runs,
# leaves the snapshots out and says so once; a dumpimage other than auto or off is an error
add_deck_test(scene_shearcell_snapshots_left_out ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var NT 7 --var steps 2000 --var thermo 1000 --var snapevery 1000 --var dumpimage off --var out cell
  --expect "^\\s+2000\\s+0.2\\s+56\\s"
  --expect "^NOTE: in.shearcell: snapevery = 1000: snapshots left out: dumpimage = off$"
  --reject "(?s)^NOTE: in.shearcell: snapevery.*^NOTE: in.shearcell: snapevery" --expect-files "cell.*.png" 0)
add_deck_test(scene_shearcell_bad_dumpimage ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var dumpimage yes --expect-error "ERROR: in.shearcell: dumpimage = yes: must be auto or off")
# norot D: the bulk discs below D r do not turn (fix nve, spin 0) while the others do; a bad
# value is an error naming it
add_deck_test(scene_shearcell_norot ${CMAKE_SOURCE_DIR}/tests/decks/norot_spins.in
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell --var NT 7 --var steps 2000
  --var thermo 1000 --var norot 2.5 --var out cell
  --expect "^in.shearcell: norot 2.5: 7 bulk discs do not turn, 35 do$"
  --expect "^norot spins: still 0 to 0, turning (?!0 to 0)")
add_deck_test(scene_shearcell_bad_norot ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var norot -1 --expect-error "ERROR: in.shearcell: norot = -1: must be >= 0 \\(a height in r\\)")
# wallspin 1: the wall discs turn about fixed centres (their own integrator, forces zeroed) and
# the wall's stresses come from fix setforce's sums; a bad value is an error naming it
add_deck_test(scene_shearcell_wallspin ${CMAKE_SOURCE_DIR}/tests/decks/wallspin.in
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell --var NT 7 --var steps 2000
  --var thermo 1000 --var jitter 0.1 --var settle 5000 --var wallspin 1 --var out cell
  --expect "^in.shearcell: wallspin 1: 7 wall discs turn about fixed centres$"
  --expect "^wallspin spins: (?!0 to 0)" --expect "^wallspin velocities: 0 to 0, 0 to 0$"
  --expect "^wallspin moved: 0 at most$" --expect "^wallspin stresses: shear [1-9]\\S* normal [1-9]")
add_deck_test(scene_shearcell_bad_wallspin ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var wallspin yes --expect-error "ERROR: in.shearcell: wallspin = yes: must be 0 or 1 \\(1: the wall discs turn\\)")
add_deck_test(scene_shearcell_options ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var NT 7 --var steps 2000 --var thermo 1000 --var toprot 1 --var dashpot 0 --var attract 0
  --var friction 0 --var layerevery 1000 --var ramp 0
  --expect "Created 56 atoms" --expect "7 atoms in group wall" --expect "^\\s+2000\\s+0.2\\s+56\\s")
# the paper's cell is the same on 1 and 2 ranks (with every term off, an undamped impact is
# chaotic and round-off grows to O(1) within 2000 steps: that case is left out)
add_deck_test(scene_shearcell_serial_mpi ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell
  --var NT 9 --var steps 3000 --var thermo 500 --same-as-np 2 --rtol 1e-7)
set_tests_properties(scene_shearcell3d_smoke scene_shearcell_snapshots scene_shearcell_options
  scene_shearcell_serial_mpi scene_shearcell_snapshots_left_out scene_shearcell_bad_dumpimage
  scene_shearcell_norot scene_shearcell_bad_norot scene_shearcell_wallspin scene_shearcell_bad_wallspin
  PROPERTIES LABELS "deck;scene")

# the deck's disorder options (issue 13, doc/disorder.md), on 81-disc cells of a few thousand steps
# at most.  Defaults: the default deck, the same with jitter 0 poly 0 packing lattice settle 0
# given, and the deck as it was before the options (git show of that commit; skipped, exit 77,
# where the checkout has no such history) write the same wall.dat, layers.dat and thermo, byte
# for byte, on 1 and on 2 ranks
set(deck_before_disorder 5f3122d2c13ef832abec489f4adae5cef249f266)
add_test(NAME scene_disorder_defaults COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py
  defaults --old-commit ${deck_before_disorder})
add_test(NAME scene_disorder_defaults_mpi COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py
  defaults --np 2 --old-commit ${deck_before_disorder})
# jitter: the same cell from the same seed (also on 2 ranks), another from another, within range,
# no overlap; poly (2D and 3D): radii in range, wall at r, mean mass 1, mass ~ r^dim, no overlap;
# poured (serial, and polydisperse on 2 ranks): NT^2 discs, NT on top, no overlap deeper than
# overlap/warn after settling
add_test(NAME scene_disorder_jitter COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py jitter)
add_test(NAME scene_disorder_poly COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py poly)
add_test(NAME scene_disorder_poly3d COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py poly --dim 3)
add_test(NAME scene_disorder_poured COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py poured)
add_test(NAME scene_disorder_poured_poly_mpi COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py
  poured --np 2 --poly 0.1)
# poured in 3D (the box turned after the pour): the counts, one top sphere per column, the
# lattice's wall plane and depth, no deep overlap; serially and polydisperse on 2 ranks
add_test(NAME scene_disorder_poured3d COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py poured --dim 3)
add_test(NAME scene_disorder_poured3d_poly_mpi COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py
  poured --dim 3 --np 2 --poly 0.1)
# resume FILE (doc/checkpoints.md) of a poured cell: no second pour, the same wall.dat
add_test(NAME scene_disorder_poured_resume COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py poured-resume)
# wallfreeze D: the settled cell's discs below D r join the wall where they settled and stay;
# counts on 2 ranks; errors for a D reaching the top layer and D < 0; resumed as uninterrupted
add_test(NAME scene_disorder_wallfreeze COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py wallfreeze)
add_test(NAME scene_disorder_wallfreeze_resume COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py
  wallfreeze-resume)
set_tests_properties(scene_disorder_defaults scene_disorder_defaults_mpi scene_disorder_jitter
  scene_disorder_poly scene_disorder_poly3d scene_disorder_poured scene_disorder_poured_poly_mpi
  scene_disorder_poured_resume scene_disorder_wallfreeze scene_disorder_wallfreeze_resume
  scene_disorder_poured3d scene_disorder_poured3d_poly_mpi
  PROPERTIES ENVIRONMENT "${test_env}" LABELS scene TIMEOUT 1800 SKIP_RETURN_CODE 77)
# bad values stop the deck with an error that names the variable and the value
set(shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell)
add_deck_test(scene_disorder_bad_jitter ${shearcell} --var jitter -0.1
  --expect-error "ERROR: in.shearcell: jitter = -0.1: must be >= 0")
add_deck_test(scene_disorder_bad_poly ${shearcell} --np 2 --var poly 1
  --expect-error "ERROR: in.shearcell: poly = 1: must be in \\[0, 1\\)")
add_deck_test(scene_disorder_bad_packing ${shearcell} --var packing heap
  --expect-error "ERROR: in.shearcell: packing = heap: must be lattice or poured")
add_deck_test(scene_disorder_bad_settle ${shearcell} --var settle -1
  --expect-error "ERROR: in.shearcell: settle = -1: must be >= 0")
# a pour that ends at poursteps with every disc in but not at rest says so (81 discs are in
# after about 24500 steps and at rest, restke 1e-4, after 37000)
add_deck_test(scene_disorder_pour_not_at_rest ${shearcell} --var NT 9 --var packing poured
  --var poursteps 25000 --var steps 100
  --expect "WARNING: in.shearcell: packing poured: not at rest after poursteps = 25000 steps")
# and so does a cell still moving at the end of settle (a jittered cell compacts for longer)
add_deck_test(scene_disorder_settle_not_at_rest ${shearcell} --var NT 9 --var jitter 0.1 --var settle 300
  --var steps 100 --expect "WARNING: in.shearcell: not at rest after settle = 300 steps")
set_tests_properties(scene_disorder_bad_jitter scene_disorder_bad_poly scene_disorder_bad_packing
  scene_disorder_bad_settle scene_disorder_pour_not_at_rest scene_disorder_settle_not_at_rest
  PROPERTIES LABELS "deck;scene")
# tools/sweep keeps one sweep per folder (a second one refuses, naming the folder and the pid
# holding it, or with --wait waits) and a run's settings with its folder (another steps, a
# variable set or not, another deck: refused, naming the run, the setting and both values)
add_test(NAME scene_sweep_folder COMMAND ${Python3_EXECUTABLE} ${scene}/test_sweep_folder.py -v)
set_tests_properties(scene_sweep_folder PROPERTIES ENVIRONMENT "${test_env}" LABELS scene TIMEOUT 1800)
# the pour and the settle stop at rest (restke, doc/disorder.md): a poured cell of 729 discs, whose
# settle of 20000 steps (the count poured cells settled for before) ends with the cell moving
# (0.07 per disc): that settle warns, with the kinetic energy; the default cap settles it to rest
# (42000 steps), stopping at the first check below restke, the kinetic energy it prints the mean
# of the last 1000 steps' thermo; the pour likewise.  On NT 9 also: stopped at rest is the settle
# of that many steps bit for bit (restke 0), restke 1e-2 stops sooner, restke -1 an error.
# 3D: 900 spheres (15 x 15 x 4), a settle of 10000 steps warns, the default reaches rest (23000).
# About 6 s and 11 s of CPU on a quiet 2-core machine
add_test(NAME scene_disorder_rest COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py rest)
add_test(NAME scene_disorder_rest3d COMMAND ${Python3_EXECUTABLE} ${scene}/check_disorder.py rest --dim 3)
set_tests_properties(scene_disorder_rest scene_disorder_rest3d
  PROPERTIES ENVIRONMENT "${test_env}" LABELS scene TIMEOUT 1800)
