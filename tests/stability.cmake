# Stability and accuracy (issue 7): energy conservation against dt, hard cases of the shear
# cell, the style's warnings and errors before anything else goes wrong, restart continuity.
# Every test here carries the label `stability` (GoogleTest ones also `unit`, so that the
# sanitizer pass of tools/test runs them).

add_lammps_gtest(test_stability)
set_tests_properties(test_stability PROPERTIES LABELS "unit;stability")
