# Smoke test of the benchmark suite (tools/bench): the tiniest sizes, one repeat, serial, no
# callgrind; it checks that the suite runs and writes its table, it times nothing.
add_test(NAME bench_tiny COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/bench --tiny
  --no-callgrind --no-mpi --out ${CMAKE_CURRENT_BINARY_DIR}/bench-tiny)
set_tests_properties(bench_tiny PROPERTIES ENVIRONMENT "${test_env}" LABELS bench TIMEOUT 120
  PASS_REGULAR_EXPRESSION "wrote .*bench.md")
