# Peer decks: LAMMPS's own granular example decks (examples/pour, examples/granregion of the
# LAMMPS source in use) and a fix deposit deck of ours (tests/peer), each run from its empty
# box with gran/hooke/cohesive and with pair_style granular in place of the deck's pair
# style, serially and on 2 ranks; thermo must agree to round-off up to the step where
# granular stops agreeing with itself (with another neighbor skin, or with its coefficients
# rounded the other way).  tests/peer/peer_decks.py does the work; doc/crosscheck.md ("Peer
# decks") has the numbers.  Label `peer`.
set(peer_examples ${LAMMPS_SOURCE_DIR}/../examples)
set(peer ${CMAKE_CURRENT_SOURCE_DIR}/peer)

# add_peer_deck(<name> <deck> <peer_decks.py arguments>...): one test per rank count, each
# writing under its own folder of the build tree
function(add_peer_deck name deck)
  if(NOT EXISTS ${deck})
    message(STATUS "Peer deck ${deck} not in this LAMMPS source: test peer_${name} left out")
    return()
  endif()
  needs_prefix(prefix NEEDS GRANULAR)
  foreach(np 1 2)
    set(test peer_${name}_np${np})
    add_test(NAME ${test} COMMAND ${prefix} ${Python3_EXECUTABLE} ${peer}/peer_decks.py ${deck}
      --workdir ${CMAKE_CURRENT_BINARY_DIR}/peer/${test} --np ${np} ${ARGN})
    # ranks waiting for a message yield the core: on a machine busy with other jobs a
    # busy-polling rank starves its partner (deposit on 2 ranks: 90 s against 42 s)
    # The timeout is for a hang: under a competing load at nice 19 the 2-rank decks ran out of
    # 900 s (doc/testing.md)
    set_tests_properties(${test} PROPERTIES ENVIRONMENT "${test_env};OMPI_MCA_mpi_yield_when_idle=1"
      LABELS peer TIMEOUT 3600)
    needs_skip(${test} "${prefix_packages}")
  endforeach()
endfunction()

# the effective mass m/2 of two spheres of the deck's (mean) diameter and density: the decks'
# pair styles scale their dashpots by it, ours and granular's `damping velocity` do not
set(meff_d1 "0.5*4/3*PI*0.5^3")

# spheres poured into a box, 402 every 3162 steps (1608 by step 12000): the first pile forms
# after about 4500 steps
add_peer_deck(pour ${peer_examples}/pour/in.pour --steps 12000 --thermo 200 --meff ${meff_d1})
# the 2D pour (diameters 0.5 to 1, Hertzian in the deck: mapped to Hooke with the same kn)
add_peer_deck(pour_2d ${peer_examples}/pour/in.pour.2d --steps 12000 --thermo 200
  --meff "0.5*4/3*PI*0.375^3")
# 100 spheres of type 2 poured into a box (fix wall/gran/region, pair_style hybrid with one
# sub-style): 4000 steps of its first run, before the box turns
add_peer_deck(granregion_box ${peer_examples}/granregion/in.granregion.box --steps 4000
  --thermo 100 --meff ${meff_d1})
# 2000 spheres poured at once into a cone (units si, neighbor multi, fix balance): 12000
# steps of the fill, its first run
add_peer_deck(granregion_funnel ${peer_examples}/granregion/in.granregion.funnel --steps 12000
  --thermo 500 --meff "0.5*v_density*4/3*PI*(0.5*(v_rlo+v_rhi))^3")
# one sphere every 10 steps dropped onto a floor (fix deposit)
add_peer_deck(deposit ${peer}/in.deposit.sphere --steps 10000 --thermo 100 --meff ${meff_d1})

# The same decks with their walls ours too (--walls): fix wall/gran and wall/gran/region
# (hooke/history, hertz/history) become wall/gran/cohesive(/region) in ours and wall/gran(/region)
# granular hooke ... damping velocity in the granular runs, the wall's dashpot scaled by the
# particle's mass (2 meff: a wall contact's effective mass is m).  The wall's friction is off in
# every run: LAMMPS's wall takes the friction torque's lever R_i, ours R_i + gap/2, a difference
# of the law that separates the trajectories from the first sliding wall contact on
# (doc/crosscheck.md, "Peer decks": measured with --wall-friction, not a test)
add_peer_deck(walls_pour ${peer_examples}/pour/in.pour --walls --steps 12000 --thermo 200
  --meff ${meff_d1})
add_peer_deck(walls_granregion_box ${peer_examples}/granregion/in.granregion.box --walls
  --steps 4000 --thermo 100 --meff ${meff_d1})
add_peer_deck(walls_granregion_funnel ${peer_examples}/granregion/in.granregion.funnel --walls
  --steps 12000 --thermo 500 --meff "0.5*v_density*4/3*PI*(0.5*(v_rlo+v_rhi))^3")
