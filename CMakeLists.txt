# Build the LAMMPS plugin grancohesiveplugin.so (pair_style gran/hooke/cohesive)
# against a LAMMPS source tree, and its tests against a LAMMPS build.
#
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/path/to/lammps        # tree (or its src/)
#   cmake -S . -B build -DLAMMPS_BINARY_DIR=/path/to/lammps/build   # a CMake build of LAMMPS
#
# With neither, the host LAMMPS that tools/setup caches is used.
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

# A LAMMPS build folder knows its source tree.
if(NOT LAMMPS_SOURCE_DIR AND LAMMPS_BINARY_DIR AND EXISTS "${LAMMPS_BINARY_DIR}/CMakeCache.txt")
  load_cache("${LAMMPS_BINARY_DIR}" READ_WITH_PREFIX HOST_ lammps_SOURCE_DIR LAMMPS_SIZES)
  if(HOST_lammps_SOURCE_DIR)    # LAMMPS's cmake/ folder: the headers are in ../src
    get_filename_component(LAMMPS_SOURCE_DIR "${HOST_lammps_SOURCE_DIR}/../src" ABSOLUTE)
  endif()
  if(HOST_LAMMPS_SIZES)
    set(LAMMPS_SIZES "${HOST_LAMMPS_SIZES}")
  endif()
endif()
if(NOT LAMMPS_SOURCE_DIR)
  file(GLOB cached_src LIST_DIRECTORIES true "${default_cache}/lammps-20250204/source/lammps-*/src")
  if(cached_src)
    list(GET cached_src 0 LAMMPS_SOURCE_DIR)
  endif()
endif()
if(NOT LAMMPS_BINARY_DIR AND EXISTS "${default_cache}/lammps-20250204/build/liblammps.so")
  set(LAMMPS_BINARY_DIR "${default_cache}/lammps-20250204/build")
endif()
if(EXISTS "${LAMMPS_SOURCE_DIR}/src/pair.h")
  set(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}/src")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/pair.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammpsplugin.h")
  message(FATAL_ERROR "No LAMMPS source found (looked for pair.h and lammpsplugin.h in "
    "'${LAMMPS_SOURCE_DIR}'). Run tools/setup, or pass -DLAMMPS_SOURCE_DIR=/path/to/lammps.")
endif()
message(STATUS "LAMMPS headers: ${LAMMPS_SOURCE_DIR}")

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS CXX)

string(TOUPPER "${LAMMPS_SIZES}" sizes_upper)
add_library(lammps_headers INTERFACE)
target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}")
target_compile_definitions(lammps_headers INTERFACE LAMMPS_${sizes_upper})
target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)

if(GRANCOH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(grancohesiveplugin MODULE
  src/grancohesiveplugin.cpp
  src/pair_gran_hooke_cohesive.cpp)
target_link_libraries(grancohesiveplugin PRIVATE lammps_headers)
target_compile_options(grancohesiveplugin PRIVATE -Wall -Wextra)
set_target_properties(grancohesiveplugin PROPERTIES PREFIX "" SUFFIX ".so")

if(GRANCOH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
