# Unit tests of the Python package python/grancohesive with pytest (Debian's python3-pytest,
# which tools/setup installs): label pytest, one test per file of tests/pytest/.  They run no
# LAMMPS: synthetic signals, tables, log text and restart files with known answers.  pytest's
# temporary folders go under the build folder (--basetemp), and it writes no cache or
# bytecode into the source tree.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing
  OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(WARNING "No pytest for ${Python3_EXECUTABLE} (Debian: python3-pytest): the tests of "
    "label pytest are left out")
  return()
endif()
set(pytest_env ${test_env} "PYTHONDONTWRITEBYTECODE=1")
foreach(part slips fits restarts tables thermo plan)
  add_test(NAME pytest_${part} COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider
    --basetemp=${test_tmp}/pytest_${part} --rootdir=${CMAKE_CURRENT_SOURCE_DIR}/pytest
    ${CMAKE_CURRENT_SOURCE_DIR}/pytest/test_${part}.py)
  set_tests_properties(pytest_${part} PROPERTIES ENVIRONMENT "${pytest_env}" LABELS pytest TIMEOUT 300)
endforeach()
