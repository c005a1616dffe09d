# Stability and accuracy: energy conservation against dt, hard cases of the shear
# cell, the style's warnings and errors before anything else goes wrong, restart continuity.
# Every test here carries the label `stability` (GoogleTest ones also `unit`, so that the
# sanitizer pass of tools/test runs them).

add_lammps_gtest(test_stability)
set_tests_properties(test_stability PROPERTIES LABELS "unit;stability")

# deck-level stability tests: stability_check.py runs a deck and checks what it printed
function(add_stability_deck name)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/decks/stability_check.py ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${test_env}" LABELS "deck;stability")
endfunction()
set(energy_deck ${CMAKE_CURRENT_SOURCE_DIR}/decks/shearcell_energy.in
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell --var out cell --var thermo 1000000)

# hard cases: no NaN, no lost atoms (the deck has thermo_modify lost error), a bounded energy
# residual (work on the top row - dissipation - change of energy, relative to the work)
add_stability_deck(stability_high_pressure_fast ${energy_deck} --var NT 13 --var p 1e6 --var vfr 5
  --var ramp 0.05 --var nrun 3000 --finite --bound v_eerr 1e-3 --bound c_pp[3] 0.5)
add_stability_deck(stability_vfr50 ${energy_deck} --var NT 13 --var vfr 50 --var nrun 4000
  --finite --bound v_eerr 0.03 --bound c_pp[3] 0.5)
add_stability_deck(stability_5041_discs ${energy_deck} --var NT 71 --var nrun 1000
  --finite --bound v_eerr 1e-3 --expect "5112 atoms")
add_stability_deck(stability_stiff_springs ${energy_deck} --var NT 13 --var vfr 5 --var kn 5e8
  --var dt 1e-5 --var every 100 --var outevery 1000 --var nrun 20000 --finite --bound v_eerr 1e-4
  --expect "(?s)^((?!WARNING: Pair gran/hooke/cohesive: timestep).)*$")

# what the model cannot do is reported for what it is, before anything else goes wrong
add_stability_deck(stability_load_too_large ${energy_deck} --var NT 9 --var p 1e7 --var vfr 5
  --var nrun 1000 --may-fail
  --first "WARNING: Pair gran/hooke/cohesive: overlap [0-9.e+-]+ of atoms [0-9]+ and [0-9]+ exceeds overlap/warn 0.25")
add_stability_deck(stability_deep_overlap_start ${energy_deck} --var NT 13 --var displace 0.8
  --var nrun 1000 --may-fail
  --first "WARNING: Pair gran/hooke/cohesive: overlap [0-9.e+-]+ of atoms [0-9]+ and [0-9]+ exceeds overlap/warn 0.25 of R_i \\+ R_j = 2 at step 0")
add_stability_deck(stability_coincident_start ${energy_deck} --var NT 13 --var coincide 1
  --var nrun 1000 --may-fail
  --first "ERROR.*Pair gran/hooke/cohesive: atoms [0-9]+ and [0-9]+ coincide at step 0")

# restart: a run split by write_restart / clear / read_restart (pair_style and pair_coeff come
# back from the file alone) against the same run unsplit, serially and on 2 ranks.  The count
# of pairs in the attraction zone (c_pp[2]) is left out: touching discs sit at delta = 0, where
# round-off decides the sign of the gap.
set(restart_deck ${CMAKE_CURRENT_SOURCE_DIR}/decks/restart_split.in --var split 1 --ignore c_pp[2])
foreach(np 1 2)
  # no velocity-dependent force: the same trajectory to round-off
  add_stability_deck(stability_restart_spring_np${np} ${restart_deck} --np ${np} --var terms spring
    --compare-var split 0 --rtol 1e-9)
  # every term: a restart is exactly a second `run` command, bit for bit ...
  add_stability_deck(stability_restart_is_second_run_np${np} ${restart_deck} --np ${np} --var terms all
    --compare-var split 2 --rtol 0)
  # ... and both differ from the unsplit run by the setup force computed from the full-step
  # velocities (measured: 1.2e-4 relative at most, in the wall shear force; doc/accuracy.md)
  add_stability_deck(stability_restart_damped_np${np} ${restart_deck} --np ${np} --var terms all
    --compare-var split 0 --rtol 1e-3 --min-diff 1e-8)
endforeach()
