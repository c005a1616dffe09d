# Cross-checks against LAMMPS's granular styles and serial against MPI (issue 4, doc/crosscheck.md)
add_lammps_gtest(test_crosscheck)
