# Smoke test of the benchmark suite (tools/bench): the tiniest sizes, one repeat, serial, no
# callgrind.  It checks that the suite runs every scene and writes its tables (the suite's own
# check of its output sets the exit code); it asserts no time, so the load of the machine
# cannot fail it.
# It times pair_style granular and gran/hooke too: it needs the GRANULAR package.
needs_prefix(granular NEEDS GRANULAR)
add_test(NAME bench_tiny COMMAND ${granular} ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench --tiny
  --no-callgrind --no-mpi --out ${CMAKE_CURRENT_BINARY_DIR}/bench-tiny)
set_tests_properties(bench_tiny PROPERTIES ENVIRONMENT "${test_env}" LABELS bench TIMEOUT 600)
needs_skip(bench_tiny "${granular_packages}")

# the tables when a section was too short to time (0 CPU time): reported, never divided by
add_test(NAME bench_too_short_runs COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_tables.py -v)
set_tests_properties(bench_too_short_runs PROPERTIES ENVIRONMENT "${test_env}" LABELS bench)

# Smoke test of tools/scaling (doc/scaling.md): the 168-sphere 3D shear cell on 1 and 2 ranks,
# 5 steps; the tool exits non-zero unless its CSV has a row for both.  Then the model runs on
# that CSV (tables, no figures).  Neither asserts a time or a count.
add_test(NAME scaling_tiny COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/scaling measure
  --tiny --out ${CMAKE_CURRENT_BINARY_DIR}/scaling-tiny/counts.csv)
set_tests_properties(scaling_tiny PROPERTIES ENVIRONMENT "${test_env}" LABELS bench TIMEOUT 600
  FIXTURES_SETUP scaling_tiny_csv)
add_test(NAME scaling_model_tiny COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/scaling model
  --counts ${CMAKE_CURRENT_BINARY_DIR}/scaling-tiny/counts.csv
  --timed ${CMAKE_CURRENT_BINARY_DIR}/scaling-tiny/counts.csv --figures ""
  --tables ${CMAKE_CURRENT_BINARY_DIR}/scaling-tiny/tables.md)
set_tests_properties(scaling_model_tiny PROPERTIES ENVIRONMENT "${test_env}" LABELS bench TIMEOUT 600
  FIXTURES_REQUIRED scaling_tiny_csv)

# tools/bench on a LAMMPS without OPENMP (threads table left out, with a note) or without
# GRANULAR (an error naming it): the host LAMMPS behind a wrapper that hides the package
add_test(NAME bench_without_packages COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/test_packages.py -v)
set_tests_properties(bench_without_packages PROPERTIES ENVIRONMENT "${test_env}" LABELS bench TIMEOUT 600)
