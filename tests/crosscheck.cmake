# Cross-checks against LAMMPS's granular styles and serial against MPI (doc/crosscheck.md)
add_lammps_gtest(test_crosscheck NEEDS GRANULAR)    # pair_style granular and gran/hooke

# Serial against MPI: the 2D and 3D shear cells (frozen wall, driven top, range 0.05) give the
# same thermo output on 1, 2 and 4 ranks and on several processor grids over 1000 steps; the
# base run (4 ranks, 4x1x1) must have atoms that crossed a subdomain boundary while in the
# attraction zone.  Measured: 2D within 3e-10, 3D within 4e-12 (doc/crosscheck.md).
add_deck_test(deck_shear2d_ranks_grids ${decks}/shear2d_mpi.in --np 4 --grid 4x1x1
  --same-as-np 1 --same-as-grid 2 2x1x1 --same-as-grid 2 1x2x1
  --same-as-grid 4 2x2x1 --same-as-grid 4 1x4x1 --rtol 1e-8
  --expect "crossers in attraction zone: [1-9]")
add_deck_test(deck_shear3d_ranks_grids ${decks}/shear3d_mpi.in --np 4 --grid 4x1x1
  --same-as-np 1 --same-as-grid 2 2x1x1 --same-as-grid 2 1x1x2
  --same-as-grid 4 2x2x1 --same-as-grid 4 1x2x2 --same-as-grid 4 1x1x4 --rtol 1e-8
  --expect "crossers in attraction zone: [1-9]")
# without comm_modify vel yes the style stops with its own error, on every rank count
foreach(np 1 2 4)
  foreach(cell shear2d shear3d)
    add_deck_test(deck_${cell}_no_comm_vel_np${np} ${decks}/${cell}_mpi.in --np ${np} --var commvel no
      --expect-error "requires ghost atoms to store velocities: use comm_modify vel yes"
      --reject "MPI_ABORT|Segmentation|signal [0-9]")
  endforeach()
endforeach()
