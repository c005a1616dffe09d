# examples/python/shearcell.py drives LAMMPS through the Python module of the LAMMPS in use, in
# place: its source tree's python/ folder on PYTHONPATH, its liblammps.so and the plugin on
# LD_LIBRARY_PATH (label python)
get_filename_component(lammps_python "${LAMMPS_SOURCE_DIR}/../python" ABSOLUTE)
if(NOT EXISTS "${lammps_python}/lammps/core.py")
  message(WARNING "No Python module in the LAMMPS source tree (${lammps_python}/lammps): "
    "the test of examples/python is left out")
  return()
endif()
set(python_env ${test_env} "PYTHONPATH=${lammps_python}:${test_pythonpath}"
  "LD_LIBRARY_PATH=${LAMMPS_BINARY_DIR}:${CMAKE_BINARY_DIR}")
set(check_py ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_shearcell_py.py)
# 90 discs at p = 2e4, v_fr = 1: a slip every lattice spacing over v_fr (2r / v_fr = 2), the
# load carried by the wall (mean normal stress = p), and the critical stress and period of the
# wall force read from Python those of the deck's own wall.dat
add_test(NAME python_shearcell COMMAND ${check_py} --expect slips 3 5 --expect period 1.9 2.1
  --expect normal 1.9e4 2.1e4 --expect ranks 1 1 --deck-rtol 0.02
  -- --NT 9 --steps 80000 --p 2e4 --vfr 1.0)
# under mpirun LAMMPS runs on every rank and finds the same slip
add_test(NAME python_shearcell_mpi COMMAND ${check_py} --np 2 --same-as-np 1 --expect ranks 2 2
  --expect slips 1 1 -- --NT 9 --steps 15000 --p 2e4 --vfr 1.0)
set_tests_properties(python_shearcell python_shearcell_mpi PROPERTIES ENVIRONMENT "${python_env}"
  LABELS "python;scene" TIMEOUT 1800)

# tools/python from a clean environment (no PYTHONPATH, no LD_LIBRARY_PATH), serial and on 2
# ranks: the module, the library and the plugin of the LAMMPS under test
add_test(NAME python_tools_python COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/python/check_tools_python.py)
add_test(NAME python_tools_python_mpi COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/python/check_tools_python.py --np 2)
set_tests_properties(python_tools_python python_tools_python_mpi PROPERTIES
  ENVIRONMENT "${test_env}" LABELS python TIMEOUT 600)
