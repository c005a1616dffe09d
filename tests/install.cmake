# `cmake --install` into a folder of this build tree, then LAMMPS run with LAMMPS_PLUGIN_PATH
# set from the installed modulefile on a deck without a `plugin load` line (label install)
add_test(NAME install_plugin_path COMMAND ${Python3_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.py ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/decks/two_discs.in)
set_tests_properties(install_plugin_path PROPERTIES ENVIRONMENT "${test_env}" LABELS "install;deck")
