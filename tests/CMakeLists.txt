# Tests: GoogleTest programs driving LAMMPS through its library interface, and deck-level
# tests that run tools/lmp and check what it printed.
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

if(NOT LAMMPS_BINARY_DIR OR NOT EXISTS "${LAMMPS_BINARY_DIR}/liblammps.so")
  message(FATAL_ERROR "The tests need a shared LAMMPS build: set -DLAMMPS_BINARY_DIR "
    "(a folder with liblammps.so and lmp) or -DGRANCOH_TESTS=off")
endif()
add_library(liblammps SHARED IMPORTED)
set_target_properties(liblammps PROPERTIES IMPORTED_LOCATION "${LAMMPS_BINARY_DIR}/liblammps.so")

set(plugin_file "$<TARGET_FILE:grancohesiveplugin>")
set(test_env "GRANCOH_BUILD=${CMAKE_BINARY_DIR}" "GRANCOH_LMP=${LAMMPS_BINARY_DIR}/lmp"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")

function(add_lammps_gtest name)
  add_executable(${name} ${name}.cpp main.cpp)
  target_link_libraries(${name} PRIVATE lammps_headers liblammps GTest::gtest)
  target_compile_definitions(${name} PRIVATE GRANCOH_PLUGIN="${plugin_file}")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_dependencies(${name} grancohesiveplugin)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${test_env}" LABELS unit)
endfunction()

add_lammps_gtest(test_two_body)
add_lammps_gtest(test_balance)
