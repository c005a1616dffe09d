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

# examples/granular/in.pour.drum: 2000 spheres of each of two types poured into a drum (a z
# cylinder and a bottom plane, fix wall/gran/region granular on rotating regions, fix balance),
# at step 2000 delete_atoms (of a dynamic group last updated at step 0, in the empty box: it
# deletes none), a lid, gravity turned to -y and the drum rotating (rotate v_theta) for 3000
# steps.  Its pair_style granular (hertz/material with tsuji damping and mindlin; type
# 2 jkr with rolling and twisting) and walls (hertz/material) have no classic numbers to map:
# both sides take the Hookean law with the coefficients below (--hooke, --wall-hooke), the rest
# of the deck as LAMMPS wrote it but 500 spheres of each type (--pour), so that the chaos step
# comes after the lid and the gravity switch (with the deck's 2000, at step 1400, before them).
# kn 1e4: the pour's impacts (speed sqrt(2 g 50) = 32) then overlap a sphere of the mean size
# (d 0.75) 0.15 into the wall and 0.105 into another, against 0.13 and 0.11 for the deck's
# Hertzian contact (E 1e5, poisson 0.3).  gamman: the deck's restitution (tsuji: 0.2 between
# spheres, 0.1 against the walls) for the linear dashpot, gamman = 2 zeta sqrt(kn meff), zeta =
# -ln e / sqrt(pi^2 + ln^2 e), at the mean size (meff m/2 between spheres, m at a wall).
# xt 1.0 and mu 0.5: the deck's mindlin xgammat and mu.  Rolling, twisting and the JKR adhesion
# are left out (ours has none; with range 0 no attraction either), and the walls' friction is off
# as for the other peer_walls decks (the torque's lever).  With it off the rotation exerts no
# force: the drum's cylinder and planes turn about their own axis and normal.
set(drum_kn 1e4)
set(drum_meff "0.5*4/3*PI*0.375^3")
add_peer_deck(walls_drum ${peer_examples}/granular/in.pour.drum --walls --steps 5000 --thermo 100
  --pour 500
  --hooke ${drum_kn} "2*(-ln(0.2)/sqrt(PI^2+ln(0.2)^2))*sqrt(${drum_kn}*${drum_meff})" 1.0 0.5
  --wall-hooke ${drum_kn} "2*(-ln(0.1)/sqrt(PI^2+ln(0.1)^2))*sqrt(${drum_kn}*2*${drum_meff})"
  1.0 0.5)
