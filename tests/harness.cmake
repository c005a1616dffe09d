# LAMMPS's own harness for pair styles (unittest/force-styles' test_pair_style): label harness.
# Each YAML file of tests/harness/ (reference forces, energies and stresses in LAMMPS's format)
# is run for the plain style (run 0 and a 4-step run, newton on and off, restart without
# pair_coeff, nofdotr, write_data/read_data, extract) and for the /omp style (4 threads).
# tools/setup builds test_pair_style into the LAMMPS build folder; when it is not there (a
# LAMMPS configured without -DENABLE_TESTING=on), or the harness skips a sub-test for want of a
# style or package, run_harness.py says so and the test is reported as skipped.  What the
# harness cannot check for this style, and why: doc/testing.md, "LAMMPS's harness".
# the harness of the LAMMPS build in use (-DGRANCOH_TEST_PAIR_STYLE=<program> names another)
set(harness_program "${LAMMPS_BINARY_DIR}/test_pair_style")
if(GRANCOH_TEST_PAIR_STYLE)
  set(harness_program "${GRANCOH_TEST_PAIR_STYLE}")
endif()
set(harness_dir ${CMAKE_CURRENT_SOURCE_DIR}/harness)
file(GLOB harness_yamls RELATIVE ${harness_dir} CONFIGURE_DEPENDS ${harness_dir}/*.yaml)
foreach(yaml ${harness_yamls})
  get_filename_component(case ${yaml} NAME_WE)
  # the first sub-test must run and pass; the extract tests go with it
  foreach(variant plain omp)
    if(variant STREQUAL "plain")
      set(subtests plain extract)
    else()
      set(subtests omp extract_omp)
    endif()
    set(name harness_${case}_${variant})
    # each test in a folder of its own: the harness writes its restart and data files there
    file(MAKE_DIRECTORY ${test_tmp}/${name})
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${harness_dir}/run_harness.py
      ${harness_program} ${harness_dir}/${yaml} ${harness_dir} ${subtests}
      WORKING_DIRECTORY ${test_tmp}/${name})
    set_tests_properties(${name} PROPERTIES LABELS harness SKIP_RETURN_CODE 77 TIMEOUT 600
      ENVIRONMENT "${test_env};LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:grancohesiveplugin>;OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
  endforeach()
endforeach()

# LAMMPS's DEM tests (unittest/granular, from 2026 on): tests/harness/dem/demNN-*.yaml run by the
# driver test_dem_NN, a trajectory against its reference and a closed form (here the restitution
# of a head-on collision); skipped where the LAMMPS build has no such driver
file(GLOB dem_yamls RELATIVE ${harness_dir}/dem CONFIGURE_DEPENDS ${harness_dir}/dem/dem[0-9][0-9]-*.yaml)
foreach(yaml ${dem_yamls})
  get_filename_component(case ${yaml} NAME_WE)
  string(SUBSTRING ${case} 3 2 number)
  set(name harness_${case})
  string(REPLACE "-" "_" name ${name})
  file(MAKE_DIRECTORY ${test_tmp}/${name})
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${harness_dir}/run_harness.py
    ${LAMMPS_BINARY_DIR}/test_dem_${number} ${harness_dir}/dem/${yaml} ${harness_dir}/dem
    Dem${number}.newton_on Dem${number}.newton_off
    WORKING_DIRECTORY ${test_tmp}/${name})
  set_tests_properties(${name} PROPERTIES LABELS harness SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "${test_env};LAMMPS_PLUGIN_PATH=$<TARGET_FILE_DIR:grancohesiveplugin>;OMP_PROC_BIND=false;OMP_NUM_THREADS=1")
endforeach()
