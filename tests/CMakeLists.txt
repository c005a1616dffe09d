# Tests: GoogleTest programs driving LAMMPS through its library interface, and deck-level
# tests that run tools/lmp and check what it printed.
find_package(GTest REQUIRED)
# Debian's python3 carries numpy and matplotlib for the tools; prefer it over others on PATH
find_program(Python3_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

if(NOT LAMMPS_BINARY_DIR OR NOT EXISTS "${LAMMPS_BINARY_DIR}/liblammps.so")
  message(FATAL_ERROR "The tests need a shared LAMMPS build: set -DLAMMPS_BINARY_DIR "
    "(a folder with liblammps.so and lmp) or -DGRANCOH_TESTS=off")
endif()
add_library(liblammps SHARED IMPORTED)
set_target_properties(liblammps PROPERTIES IMPORTED_LOCATION "${LAMMPS_BINARY_DIR}/liblammps.so")

set(plugin_file "$<TARGET_FILE:grancohesiveplugin>")
# every test writes under this build folder only (GRANCOH_TMP: the scripts' scratch folders;
# TEST_TMPDIR: GoogleTest's TempDir(), one folder per program), so two suites on one machine
# never share a path
set(test_tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
# the project's Python package (python/grancohesive: lammps_run, stickslip ...) and the test
# helpers (tests/decks: run_deck) on PYTHONPATH, so that a test script imports them by name
set(test_pythonpath "${CMAKE_SOURCE_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/decks")
set(test_env "GRANCOH_BUILD=${CMAKE_BINARY_DIR}" "GRANCOH_LMP=${LAMMPS_BINARY_DIR}/lmp"
  "PYTHONPATH=${test_pythonpath}"
  "GRANCOH_TMP=${test_tmp}"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")
function(gtest_env name out)
  file(MAKE_DIRECTORY ${test_tmp}/${name})
  set(${out} "${test_env};TEST_TMPDIR=${test_tmp}/${name}" PARENT_SCOPE)
endfunction()

# Optional LAMMPS packages.  A test that needs one is registered with `NEEDS <package>` (once
# per package, before its other arguments) and runs through needs.py, which asks the LAMMPS in
# use (`lmp -h`) and, when a package is missing, prints which and exits with 77: CTest reports
# the test as skipped (SKIP_RETURN_CODE), never as failed or passed.
#   needs_prefix(<var> <args>...)  <var>: the command prefix for the leading NEEDS arguments;
#                                  <var>_args: the arguments after them
set(needs_py ${CMAKE_CURRENT_SOURCE_DIR}/needs.py)
function(needs_prefix out)
  set(packages)
  set(rest ${ARGN})
  list(LENGTH rest n)
  while(n GREATER 1)
    list(GET rest 0 word)
    if(NOT word STREQUAL "NEEDS")
      break()
    endif()
    list(GET rest 1 package)
    list(APPEND packages ${package})
    list(REMOVE_AT rest 0 1)
    list(LENGTH rest n)
  endwhile()
  if(packages)
    set(${out} ${Python3_EXECUTABLE} ${needs_py} ${packages} -- PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
  set(${out}_packages ${packages} PARENT_SCOPE)
  set(${out}_args ${rest} PARENT_SCOPE)
endfunction()
# skip (never fail) a test registered through needs_prefix() when a package is missing
function(needs_skip name packages)
  if(packages)
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()
# `NEEDS <package>` for the LAMMPS packages that hold these style sources in the LAMMPS in use,
# nothing for the core: dump_image.cpp is in the core before 2026 and in GRAPHICS after
function(needs_for out)
  set(args)
  foreach(file ${ARGN})
    file(GLOB found RELATIVE "${LAMMPS_SOURCE_DIR}" "${LAMMPS_SOURCE_DIR}/*/${file}")
    if(found AND NOT EXISTS "${LAMMPS_SOURCE_DIR}/${file}")
      list(GET found 0 found)
      get_filename_component(package "${found}" DIRECTORY)
      list(APPEND args NEEDS ${package})
    elseif(NOT found AND NOT EXISTS "${LAMMPS_SOURCE_DIR}/${file}")
      message(FATAL_ERROR "No ${file} in the LAMMPS source tree ${LAMMPS_SOURCE_DIR}")
    endif()
  endforeach()
  set(${out} ${args} PARENT_SCOPE)
endfunction()

add_test(NAME needs_skips_without_package COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_needs.py -v)
set_tests_properties(needs_skips_without_package PROPERTIES ENVIRONMENT "${test_env}" LABELS unit)

# GoogleTest programs: add_lammps_gtest(<name> [NEEDS <package>]...)
function(add_lammps_gtest name)
  needs_prefix(prefix ${ARGN})
  add_executable(${name} ${name}.cpp main.cpp)
  target_link_libraries(${name} PRIVATE lammps_headers liblammps GTest::gtest)
  target_compile_definitions(${name} PRIVATE GRANCOH_PLUGIN="${plugin_file}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_dependencies(${name} grancohesiveplugin)
  set_property(TARGET ${name} PROPERTY lammps_needs ${prefix_packages})
  add_test(NAME ${name} COMMAND ${prefix} $<TARGET_FILE:${name}>)
  gtest_env(${name} env)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" LABELS unit)
  needs_skip(${name} "${prefix_packages}")
endfunction()
# <prog>_np2: the Ranks.* tests of a GoogleTest program on 2 MPI ranks (they compare with one
# process themselves)
function(add_ranks_test prog)
  add_test(NAME ${prog}_np2 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2
    $<TARGET_FILE:${prog}> --gtest_filter=Ranks.*)
  gtest_env(${prog}_np2 env)
  set_tests_properties(${prog}_np2 PROPERTIES ENVIRONMENT "${env}" LABELS unit)
endfunction()

# one program per area: a new test goes where its area is (doc/testing.md, "Where a test goes")
add_lammps_gtest(test_two_body)
add_lammps_gtest(test_balance)
add_lammps_gtest(test_input)
add_lammps_gtest(test_files)
add_lammps_gtest(test_warnings)
add_lammps_gtest(test_workflows)
add_lammps_gtest(test_special_bonds NEEDS MOLECULE)
add_lammps_gtest(test_bookkeeping)
# the global vector on 2 ranks against one process
add_ranks_test(test_bookkeeping)
# the per-atom dissipated power (fix pair), and on 2 ranks against one process
add_lammps_gtest(test_dissipation)
add_ranks_test(test_dissipation)

# fix wall/gran/cohesive: against fix wall/gran granular (skipped inside without GRANULAR), the
# law by hand, bad input, restart; and on 2 ranks against one process
add_lammps_gtest(test_wall)
add_ranks_test(test_wall)
# fix wall/gran/cohesive/region: against fix wall/gran/region granular (skipped inside without
# GRANULAR), the attraction by hand (faces, edges, corners, moving and rotating regions), bad
# input, restart; and on 2 ranks against one process
add_lammps_gtest(test_wall_region)
add_ranks_test(test_wall_region)

# deck-level tests: tools/lmp runs a deck, run_deck.py checks what it printed
#   add_deck_test(<name> [NEEDS <package>]... <run_deck.py arguments>)
function(add_deck_test name)
  needs_prefix(prefix ${ARGN})
  add_test(NAME ${name} COMMAND ${prefix} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/decks/run_deck.py ${prefix_args})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${test_env}" LABELS deck)
  needs_skip(${name} "${prefix_packages}")
endfunction()
set(decks ${CMAKE_CURRENT_SOURCE_DIR}/decks)
add_deck_test(deck_missing_plugin ${decks}/missing_plugin.in
  --expect "Open of file no_such_plugin.so failed"
  --expect-error "Unrecognized pair style 'gran/hooke/cohesive'")
add_deck_test(deck_unknown_keyword ${decks}/bad_keyword.in
  --expect-error "unknown pair_coeff keyword gammax")
add_deck_test(deck_hex2d_serial_mpi ${decks}/hex2d_all_terms.in
  --expect "Loaded|gran/hooke/cohesive" --same-as-np 2 --same-as-np 4 --rtol 1e-9)
# examples/dissipation: the per-atom dissipated power of the shear cell sums to the global
# power on 2 ranks with newton off, and the run is the one-process run
add_deck_test(deck_dissipation_np2 ${CMAKE_SOURCE_DIR}/examples/dissipation/in.dissipation --np 2
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell --var NT 10 --var nrun 400
  --var dissevery 100 --var newton off --expect "per-atom dissipation sums to the global power"
  --expect-files dissipation.heat.dump 1 --same-as-np 1 --rtol 1e-8 --atol 1e-6)
# heat snapshots where dump image is not to be had (dumpimage off stands for a LAMMPS without
# GRAPHICS): one note, the run goes on, no PNG
add_deck_test(deck_dissipation_snapshots_left_out ${CMAKE_SOURCE_DIR}/examples/dissipation/in.dissipation
  --var shearcell ${CMAKE_SOURCE_DIR}/examples/shearcell/in.shearcell --var NT 6 --var nrun 200
  --var dissevery 100 --var heatsnap 100 --var dumpimage off
  --expect "NOTE: in.dissipation: heatsnap = 100: heat snapshots left out" --expect-files "*.png" 0)

# each area of the project registers its own tests in a file of its own
foreach(area scene checkpoint crosscheck stability bench install python peer slurm drum pytest harness)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()

# the style's guards: a timestep too large for the contact, a deep overlap, and their absence
add_deck_test(deck_warns_large_timestep ${decks}/two_discs.in --var dt 5e-4
  --expect "WARNING: Pair gran/hooke/cohesive: timestep 0.0005 is 0.252 of the shortest contact period 0.001987")
add_deck_test(deck_warns_deep_overlap ${decks}/two_discs.in --var dist 0.9
  --expect "WARNING: Pair gran/hooke/cohesive: overlap 1.1 of atoms 1 and 2 exceeds overlap/warn 0.25")
# what rank 1 finds, rank 0 writes to log.lammps (-screen none, as on a cluster)
add_deck_test(deck_rank1_warning_in_log ${decks}/rank1_messages.in --np 2 --log-only
  --expect "WARNING: Pair gran/hooke/cohesive: overlap 0.9 of atoms 2 and 3 exceeds overlap/warn 0.25")
add_deck_test(deck_rank1_error_in_log ${decks}/rank1_messages.in --np 2 --log-only --var coincide 1
  --expect-error "ERROR: Pair gran/hooke/cohesive: atoms 2 and 3 coincide at step 0")
# the walls report the same way: the warning once, the error on every rank (not an abort)
foreach(wall plane region)
  if(wall STREQUAL plane)
    set(pick 0)
    set(what "Fix wall/gran/cohesive wall")
    set(where "on the wall")
  else()
    set(pick 1)
    set(what "Fix wall/gran/cohesive/region wall")
    set(where "on a surface of region floor")
  endif()
  add_deck_test(deck_wall_${wall}_rank1_warning_in_log ${decks}/wall_rank1_messages.in --np 2
    --log-only --var region ${pick}
    --expect "WARNING: ${what}: overlap 0.4 of atom 2 with the wall exceeds overlap/warn 0.25"
    --expect "^Loop time")
  add_deck_test(deck_wall_${wall}_rank1_error_in_log ${decks}/wall_rank1_messages.in --np 2
    --log-only --var region ${pick} --var coincide 1
    --expect-error "ERROR: ${what}: atom 2 has its centre ${where} at step 0")
endforeach()
add_deck_test(deck_paper_settings_are_quiet ${decks}/two_discs.in
  --expect "^Loop time" --expect "(?s)^((?!WARNING: Pair gran).)*$")

# the packed kernel's SSE2 lanes: on a CPU with AVX only GRANCOH_NO_AVX=1 reaches them; both
# lanes give the same numbers, so callgrind tells which ran (skipped without valgrind or AVX)
add_test(NAME lanes_no_avx_reaches_sse2 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lanes_check.py
  ${decks}/two_discs.in)
set_tests_properties(lanes_no_avx_reaches_sse2 PROPERTIES ENVIRONMENT "${test_env}" LABELS deck
  SKIP_RETURN_CODE 77)
foreach(prog test_balance test_crosscheck)
  if(TARGET ${prog})
    get_property(packages TARGET ${prog} PROPERTY lammps_needs)
    set(needs)
    foreach(p ${packages})
      list(APPEND needs NEEDS ${p})
    endforeach()
    needs_prefix(prefix ${needs})
    add_test(NAME ${prog}_sse2 COMMAND ${prefix} $<TARGET_FILE:${prog}>)
    gtest_env(${prog}_sse2 env)
    set_tests_properties(${prog}_sse2 PROPERTIES ENVIRONMENT "${env};GRANCOH_NO_AVX=1" LABELS unit)
    needs_skip(${prog}_sse2 "${prefix_packages}")
  endif()
endforeach()

# gran/hooke/cohesive/omp: equal to the plain style with 1, 2 and 4 threads (test_omp), and
# with 2 threads the same on 2 MPI ranks as on 1 (2D and 3D shear cells, 1000 steps)
if(GRANCOH_OMP)
  add_lammps_gtest(test_omp NEEDS OPENMP)
  foreach(cell shear2d shear3d)
    add_deck_test(deck_omp_${cell}_mpi NEEDS OPENMP ${decks}/${cell}_mpi.in --np 2 --var threads 2
      --same-as-np 1 --rtol 1e-8 --expect "gran/hooke/cohesive/omp")
  endforeach()
  # discs poured into an empty 2D box onto our wall, on 2 threads (pair, nve/disc/omp,
  # enforce2d/omp, the atoms arriving under way): the run without threads, to round-off
  add_deck_test(deck_omp_pour2d_threads NEEDS OPENMP ${decks}/pour2d_threads2.in
    --var deckdir ${decks} --compare-deck ${decks}/pour2d_threads.in --rtol 1e-9
    --expect "pour2d_threads: styles 1 2")
  # LAMMPS's fix nve/sphere/omp integrates discs as spheres whatever 'disc' says: refused by name
  add_deck_test(deck_omp_disc_integrator_refused NEEDS OPENMP ${decks}/two_discs.in --var omp 1
    --expect-error "fix 1 nve/sphere/omp ignores its disc keyword")
endif()

# the plugin's sources are formatted as LAMMPS's .clang-format says (tools/format fixes them)
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_src COMMAND ${CMAKE_SOURCE_DIR}/tools/format --check)
  set_tests_properties(format_src PROPERTIES LABELS unit)
endif()
