# Locate a LAMMPS source tree for the CSPH superproject.
#
# -D LAMMPS_SOURCE_DIR=<tree> wins.  Otherwise the pinned Debian source package is used: its
# orig tarball is looked up in (and, if missing, downloaded with apt-get into) a cache folder
# outside the clone, checked against the pinned SHA-256 and unpacked there once.

set(CSPH_LAMMPS_DEB_VERSION "20260704+dfsg-2" CACHE STRING "Debian lammps source package version")
set(CSPH_LAMMPS_TARBALL "lammps_20260704+dfsg.orig.tar.gz" CACHE STRING "orig tarball of that version")
set(CSPH_LAMMPS_SHA256 "cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62"
    CACHE STRING "SHA-256 of the orig tarball")
if(DEFINED ENV{CSPH_CACHE})
  set(_csph_cache_default "$ENV{CSPH_CACHE}")
else()
  set(_csph_cache_default "$ENV{HOME}/.cache/csph")
endif()
set(CSPH_CACHE_DIR "${_csph_cache_default}" CACHE PATH "cache for the LAMMPS tarball and tree")

function(csph_fetch_lammps out_dir)
  set(tarball "${CSPH_CACHE_DIR}/${CSPH_LAMMPS_TARBALL}")
  string(REGEX REPLACE "[+].*" "" tree_tag "${CSPH_LAMMPS_DEB_VERSION}")
  set(tree "${CSPH_CACHE_DIR}/lammps-${tree_tag}")
  if(EXISTS "${tree}/src/version.h" AND EXISTS "${tree}/cmake/CMakeLists.txt")
    set(${out_dir} "${tree}" PARENT_SCOPE)
    return()
  endif()
  file(MAKE_DIRECTORY "${CSPH_CACHE_DIR}")
  if(NOT EXISTS "${tarball}")
    message(STATUS "CSPH: fetching Debian source package lammps=${CSPH_LAMMPS_DEB_VERSION}")
    # apt-get fails on the .dsc/.debian parts that are no longer served, but still fetches the
    # orig tarball: judge by the tarball and its checksum, not by the exit code.
    execute_process(COMMAND apt-get source --download-only "lammps=${CSPH_LAMMPS_DEB_VERSION}"
                    WORKING_DIRECTORY "${CSPH_CACHE_DIR}" RESULT_VARIABLE apt_rc
                    OUTPUT_QUIET ERROR_VARIABLE apt_err)
    if(NOT EXISTS "${tarball}")
      message(FATAL_ERROR "CSPH: could not fetch ${CSPH_LAMMPS_TARBALL} with apt-get (rc ${apt_rc}):\n"
              "${apt_err}\nRun tools/setup-debian.sh (it enables deb-src lists) or pass "
              "-D LAMMPS_SOURCE_DIR=<lammps tree>.")
    endif()
  endif()
  file(SHA256 "${tarball}" sum)
  if(NOT sum STREQUAL CSPH_LAMMPS_SHA256)
    message(FATAL_ERROR "CSPH: ${tarball} has SHA-256 ${sum}, expected ${CSPH_LAMMPS_SHA256}. "
            "Delete it to fetch it again.")
  endif()
  message(STATUS "CSPH: unpacking ${CSPH_LAMMPS_TARBALL} into ${tree}")
  file(REMOVE_RECURSE "${tree}.partial")
  file(ARCHIVE_EXTRACT INPUT "${tarball}" DESTINATION "${tree}.partial")
  file(RENAME "${tree}.partial" "${tree}")
  set(${out_dir} "${tree}" PARENT_SCOPE)
endfunction()
