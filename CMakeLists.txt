# Build the LAMMPS plugin grancohesiveplugin.so (pair_style gran/hooke/cohesive)
# against a LAMMPS source tree, and its tests against a LAMMPS build of the same version.
#
#   cmake -S . -B build -DLAMMPS_BINARY_DIR=/path/to/lammps/build   # a CMake build of LAMMPS:
#                                                                   # its source tree and library
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/path/to/lammps        # tree (or its src/): the
#                        plugin; the tests if a build of the same version is found
#
# With neither, the host LAMMPS 4 Feb 2025 that tools/setup caches is used.  A source tree and
# a build of different versions is an error.  `cmake --install build --prefix P` installs the
# plugin into P/lib/lammps/plugins (see the end of this file).
cmake_minimum_required(VERSION 3.16)
project(grancohesive VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree, or its src/ folder")
set(LAMMPS_BINARY_DIR "" CACHE PATH "LAMMPS CMake build folder (liblammps.so, lmp): needed for the tests")
set(LAMMPS_SIZES "smallbig" CACHE STRING "integer sizes LAMMPS was built with (smallbig, bigbig, smallsmall)")
option(GRANCOH_SANITIZE "Build plugin and tests with AddressSanitizer and UBSan" OFF)
option(GRANCOH_TESTS "Build and register the tests" ON)

set(default_cache "$ENV{HOME}/.cache/grancohesive")
if(DEFINED ENV{GRANCOH_CACHE})
  set(default_cache "$ENV{GRANCOH_CACHE}")
endif()

# LAMMPS versions as numbers, 20250204 for "4 Feb 2025": from a source tree's src/version.h ...
function(lammps_source_version src out)
  file(STRINGS "${src}/version.h" line REGEX "define LAMMPS_VERSION ")
  if(NOT line MATCHES "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"")
    message(FATAL_ERROR "No LAMMPS version in ${src}/version.h")
  endif()
  set(day ${CMAKE_MATCH_1})
  set(year ${CMAKE_MATCH_3})
  set(months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months ${CMAKE_MATCH_2} month)
  math(EXPR number "${year} * 10000 + (${month} + 1) * 100 + ${day}")
  set(${out} ${number} PARENT_SCOPE)
endfunction()
# ... and from a build folder: the version its CMake configuration was made from
# (LAMMPSConfigVersion.cmake says 20250204 or 2025.2.4.0, by LAMMPS version)
function(lammps_build_version bin out)
  file(STRINGS "${bin}/LAMMPSConfigVersion.cmake" line REGEX "set\\(PACKAGE_VERSION \"[0-9.]+\"\\)")
  if(line MATCHES "\"([0-9][0-9][0-9][0-9])([0-9][0-9])([0-9][0-9])\"")
    set(${out} "${CMAKE_MATCH_1}${CMAKE_MATCH_2}${CMAKE_MATCH_3}" PARENT_SCOPE)
  elseif(line MATCHES "\"([0-9]+)\\.([0-9]+)\\.([0-9]+)")
    math(EXPR number "${CMAKE_MATCH_1} * 10000 + ${CMAKE_MATCH_2} * 100 + ${CMAKE_MATCH_3}")
    set(${out} ${number} PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()
# the source tree a LAMMPS build folder was configured from (its src/ folder), or ""
function(lammps_build_source bin out)
  set(${out} "" PARENT_SCOPE)
  if(EXISTS "${bin}/CMakeCache.txt")
    load_cache("${bin}" READ_WITH_PREFIX probe_ lammps_SOURCE_DIR)
    if(probe_lammps_SOURCE_DIR)    # LAMMPS's cmake/ folder: the headers are in ../src
      get_filename_component(dir "${probe_lammps_SOURCE_DIR}/../src" ABSOLUTE)
      set(${out} "${dir}" PARENT_SCOPE)
    endif()
  endif()
endfunction()

if(EXISTS "${LAMMPS_SOURCE_DIR}/src/pair.h")
  set(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}/src")
endif()
if(LAMMPS_BINARY_DIR)
  # a build folder: its own source tree and library, nothing else
  if(NOT EXISTS "${LAMMPS_BINARY_DIR}/CMakeCache.txt" OR NOT EXISTS "${LAMMPS_BINARY_DIR}/liblammps.so")
    message(FATAL_ERROR "LAMMPS_BINARY_DIR '${LAMMPS_BINARY_DIR}' is not a CMake build of LAMMPS "
      "with a shared library (CMakeCache.txt and liblammps.so; build LAMMPS with -DBUILD_SHARED_LIBS=on)")
  endif()
  lammps_build_source("${LAMMPS_BINARY_DIR}" build_src)
  lammps_build_version("${LAMMPS_BINARY_DIR}" build_version)
  if(NOT build_version AND build_src)
    lammps_source_version("${build_src}" build_version)
  endif()
  if(NOT LAMMPS_SOURCE_DIR)
    set(LAMMPS_SOURCE_DIR "${build_src}")
  elseif(EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
    lammps_source_version("${LAMMPS_SOURCE_DIR}" given_version)
    if(NOT given_version STREQUAL build_version)
      message(FATAL_ERROR "LAMMPS_SOURCE_DIR is LAMMPS ${given_version} (${LAMMPS_SOURCE_DIR}) but "
        "LAMMPS_BINARY_DIR was built from LAMMPS ${build_version} (${LAMMPS_BINARY_DIR}): the plugin "
        "and the tests must be compiled against the headers of the LAMMPS they run with.  Pass "
        "-DLAMMPS_BINARY_DIR alone: its own source tree is found from its CMake cache.")
    endif()
  endif()
elseif(NOT LAMMPS_SOURCE_DIR)
  # neither given: the host LAMMPS that tools/setup caches, source and build of one version
  file(GLOB cached_src LIST_DIRECTORIES true "${default_cache}/lammps-20250204/source/lammps-*/src")
  if(cached_src)
    list(GET cached_src 0 LAMMPS_SOURCE_DIR)
    if(EXISTS "${default_cache}/lammps-20250204/build/liblammps.so")
      set(LAMMPS_BINARY_DIR "${default_cache}/lammps-20250204/build")
    endif()
  endif()
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/pair.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "No LAMMPS source found (looked for pair.h and lammpsplugin.h in "
    "'${LAMMPS_SOURCE_DIR}'). Run tools/setup, or pass -DLAMMPS_SOURCE_DIR=/path/to/lammps.")
endif()
lammps_source_version("${LAMMPS_SOURCE_DIR}" LAMMPS_VERSION_NUMBER)

# a source tree alone: the tests need a build of the same LAMMPS (the same tree's CMake build,
# or one tools/setup cached of the same version); with none, the plugin is built alone
if(NOT LAMMPS_BINARY_DIR AND GRANCOH_TESTS)
  file(GLOB candidates LIST_DIRECTORIES true "${LAMMPS_SOURCE_DIR}/../build*"
    "${default_cache}/lammps-${LAMMPS_VERSION_NUMBER}/build")
  foreach(dir ${candidates})
    if(EXISTS "${dir}/liblammps.so" AND EXISTS "${dir}/CMakeCache.txt")
      lammps_build_version("${dir}" v)
      if(v STREQUAL LAMMPS_VERSION_NUMBER)
        get_filename_component(dir "${dir}" ABSOLUTE)
        set(LAMMPS_BINARY_DIR "${dir}")
        message(STATUS "LAMMPS build of the same version for the tests: ${dir}")
        break()
      endif()
    endif()
  endforeach()
  if(NOT LAMMPS_BINARY_DIR)
    message(WARNING "Building the plugin alone: the tests need -DLAMMPS_BINARY_DIR=<a shared-library "
      "CMake build of this LAMMPS, ${LAMMPS_VERSION_NUMBER}> (or -DGRANCOH_TESTS=off to silence this)")
    set(GRANCOH_TESTS OFF)
  endif()
endif()
if(LAMMPS_BINARY_DIR)
  load_cache("${LAMMPS_BINARY_DIR}" READ_WITH_PREFIX HOST_ LAMMPS_SIZES PKG_PLUGIN PKG_OPENMP)
  if(HOST_LAMMPS_SIZES)
    set(LAMMPS_SIZES "${HOST_LAMMPS_SIZES}")
  endif()
  if(NOT HOST_PKG_PLUGIN)
    message(FATAL_ERROR "The LAMMPS in ${LAMMPS_BINARY_DIR} was built without the PLUGIN package: "
      "it cannot load the plugin (rebuild it with -DPKG_PLUGIN=on)")
  endif()
endif()
message(STATUS "LAMMPS headers: ${LAMMPS_SOURCE_DIR} (LAMMPS ${LAMMPS_VERSION_NUMBER})")
if(LAMMPS_BINARY_DIR)
  message(STATUS "LAMMPS library for the tests: ${LAMMPS_BINARY_DIR}/liblammps.so")
endif()

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)

string(TOUPPER "${LAMMPS_SIZES}" sizes_upper)
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}")
target_compile_definitions(lammps_headers INTERFACE LAMMPS_${sizes_upper}
  LAMMPS_VERSION_NUMBER=${LAMMPS_VERSION_NUMBER})
target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)

if(GRANCOH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# gran/hooke/cohesive/omp needs a LAMMPS with the OPENMP package (it links to its ThrOMP):
# on by default where the LAMMPS build folder says it has it
set(omp_default OFF)
if(HOST_PKG_OPENMP AND EXISTS "${LAMMPS_SOURCE_DIR}/OPENMP/thr_omp.h")
  set(omp_default ON)
endif()
option(GRANCOH_OMP "Build pair_style gran/hooke/cohesive/omp (needs LAMMPS's OPENMP package)"
  ${omp_default})

add_library(grancohesiveplugin MODULE
  src/grancohesiveplugin.cpp
  src/pair_gran_hooke_cohesive.cpp
  src/pair_gran_hooke_cohesive_findings.cpp
  src/fix_wall_gran_cohesive.cpp
  src/fix_wall_gran_cohesive_region.cpp
  src/fix_nve_disc.cpp)
target_link_libraries(grancohesiveplugin PRIVATE lammps_headers)
target_compile_options(grancohesiveplugin PRIVATE -Wall -Wextra)
set_target_properties(grancohesiveplugin PROPERTIES PREFIX "" SUFFIX ".so")
if(GRANCOH_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_sources(grancohesiveplugin PRIVATE src/pair_gran_hooke_cohesive_omp.cpp
    src/fix_nve_disc_omp.cpp src/fix_enforce2d_omp.cpp)
  target_include_directories(grancohesiveplugin PRIVATE "${LAMMPS_SOURCE_DIR}/OPENMP")
  target_compile_definitions(grancohesiveplugin PRIVATE GRANCOH_OMP)
  target_link_libraries(grancohesiveplugin PRIVATE OpenMP::OpenMP_CXX)
  message(STATUS "pair_style gran/hooke/cohesive/omp, fix nve/disc/omp, fix enforce2d/omp: on")
else()
  message(STATUS "pair_style gran/hooke/cohesive/omp: off (needs a LAMMPS build with PKG_OPENMP)")
endif()

# Installation, in the layout of a cluster's software tree:
#   <prefix>/lib/lammps/plugins/grancohesiveplugin.so   (a folder for LAMMPS_PLUGIN_PATH)
#   <prefix>/share/doc/grancohesive/                    (manual page, README, example decks)
#   <prefix>/share/modulefiles/grancohesive/<version>   (prepends LAMMPS_PLUGIN_PATH)
include(GNUInstallDirs)
set(GRANCOH_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/lammps/plugins" CACHE STRING
  "where `cmake --install` puts the plugin, relative to the prefix")
install(TARGETS grancohesiveplugin LIBRARY DESTINATION ${GRANCOH_PLUGIN_INSTALL_DIR})
install(FILES doc/pair_gran_hooke_cohesive.rst doc/fix_wall_gran_cohesive.rst doc/fix_wall_gran_cohesive_region.rst doc/fix_nve_disc.rst README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples USE_SOURCE_PERMISSIONS
  PATTERN __pycache__ EXCLUDE)
# examples/python/shearcell.py and tools/stickslip.py import it from the package python/grancohesive
install(PROGRAMS tools/stickslip.py DESTINATION ${CMAKE_INSTALL_DOCDIR}/tools)
install(DIRECTORY python/grancohesive DESTINATION ${CMAKE_INSTALL_DOCDIR}/python
  PATTERN __pycache__ EXCLUDE)
# the modulefile names the plugin folder under the prefix given at install time
install(CODE "
  set(plugin_dir \"\${CMAKE_INSTALL_PREFIX}/${GRANCOH_PLUGIN_INSTALL_DIR}\")
  set(PROJECT_VERSION ${PROJECT_VERSION})
  set(LAMMPS_VERSION_NUMBER ${LAMMPS_VERSION_NUMBER})
  set(modulefile \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/modulefiles/grancohesive/${PROJECT_VERSION}\")
  message(STATUS \"Installing: \${modulefile}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/modulefile.in\" \"\${modulefile}\" @ONLY)
")

if(GRANCOH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
