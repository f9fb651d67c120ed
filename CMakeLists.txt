# CSPH: corrected SPH for large-deformation solid dynamics, built into LAMMPS as an
# out-of-tree package (src/CSPH could be dropped into a LAMMPS tree unchanged).
cmake_minimum_required(VERSION 3.20)
project(csph LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (default: pinned Debian source package)")
if(NOT LAMMPS_SOURCE_DIR)
  include(CSPHFetchLAMMPS)
  csph_fetch_lammps(_lammps_tree)
  set(LAMMPS_SOURCE_DIR "${_lammps_tree}" CACHE PATH "LAMMPS source tree" FORCE)
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "CSPH: ${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()
message(STATUS "CSPH: LAMMPS source tree ${LAMMPS_SOURCE_DIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Defaults for the LAMMPS build this project exists for; all can be overridden with -D.
set(BUILD_MPI ON CACHE BOOL "")
# OpenMP threads: LAMMPS's OPENMP package, and with it the /omp variants of the CSPH pair styles
set(BUILD_OMP ON CACHE BOOL "")
set(PKG_OPENMP ON CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
# liblammps.so, so that LAMMPS's Python module (python/lammps, loaded with ctypes) drives the same
# build as lmp: see "tools/csph python"
set(BUILD_SHARED_LIBS ON CACHE BOOL "")
set(DOWNLOAD_EIGEN3 OFF CACHE BOOL "")
# MACHDYN (smd/tlsph) is the peer code the benchmark suite runs beside CSPH (bench/).
set(PKG_MACHDYN ON CACHE BOOL "")
option(CSPH_ENABLE_TESTING "build the CSPH tests (LAMMPS's harness and our own)" ON)
if(CSPH_ENABLE_TESTING)
  set(ENABLE_TESTING ON CACHE BOOL "" FORCE)
  include(CSPHOfflineGTest)
  csph_offline_gtest()
  enable_testing()
endif()

set(CSPH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/src/CSPH")
include("${LAMMPS_SOURCE_DIR}/cmake/Modules/StyleHeaderUtils.cmake")
RegisterStyles("${CSPH_SOURCE_DIR}")
# the /omp variants (src/CSPH/OPENMP; in a LAMMPS tree they belong in src/OPENMP)
if(BUILD_OMP AND PKG_OPENMP)
  RegisterStylesExt("${CSPH_SOURCE_DIR}/OPENMP" omp CSPH_OMP_SOURCES)
endif()

add_subdirectory("${LAMMPS_SOURCE_DIR}/cmake" lammps)

file(GLOB CSPH_SOURCES CONFIGURE_DEPENDS "${CSPH_SOURCE_DIR}/*.cpp")
if(CSPH_SOURCES)
  target_sources(lammps PRIVATE ${CSPH_SOURCES})
endif()
target_include_directories(lammps PRIVATE "${CSPH_SOURCE_DIR}")
get_property(_csph_omp_sources GLOBAL PROPERTY CSPH_OMP_SOURCES)
if(_csph_omp_sources)
  target_sources(lammps PRIVATE ${_csph_omp_sources})
  target_include_directories(lammps PRIVATE "${CSPH_SOURCE_DIR}/OPENMP")
endif()
target_link_libraries(lammps PRIVATE Eigen3::Eigen)

# Let "lmp -h" and "info config" name CSPH among the installed packages: patch LAMMPS's freshly
# generated list and copy it only when it changed, so a re-configure rebuilds nothing.
set(_pkgs_dir "${CMAKE_BINARY_DIR}/lammps/styles")
file(READ "${_pkgs_dir}/lmpinstalledpkgs.h.tmp" _pkgs)
string(REPLACE "  NULL" "  \"CSPH\",\n  NULL" _pkgs "${_pkgs}")
file(WRITE "${_pkgs_dir}/lmpinstalledpkgs.h.csph" "${_pkgs}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_pkgs_dir}/lmpinstalledpkgs.h.csph"
                "${_pkgs_dir}/lmpinstalledpkgs.h")

# The environment in which LAMMPS's Python module (python/lammps of the tree, used in place)
# loads this build's liblammps.so: sourced by "tools/csph python" and given to the Python test.
set(CSPH_PYTHON_ENV "PYTHONPATH=${LAMMPS_SOURCE_DIR}/python" "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:lammps>")
set(_csph_env_lines "")
foreach(_setting ${CSPH_PYTHON_ENV})    # NAME=VALUE -> export NAME="VALUE${NAME:+:$NAME}"
  string(REGEX REPLACE "^([A-Z_]+)=(.*)$" "export \\1=\"\\2\${\\1:+:\$\\1}\"\n" _line "${_setting}")
  string(APPEND _csph_env_lines "${_line}")
endforeach()
file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/csph-env.sh" CONTENT "${_csph_env_lines}\
export LAMMPS_POTENTIALS=\"\${LAMMPS_POTENTIALS:-${CMAKE_CURRENT_SOURCE_DIR}/potentials}\"
")

add_subdirectory(tools/dispersion csph-dispersion)
if(CSPH_ENABLE_TESTING)
  add_subdirectory(unittest csph-unittest)
endif()
