# LAMMPS's unit-test tree downloads googletest; build it offline from Debian's googletest sources
# by packing /usr/src/googletest into the tarball layout LAMMPS expects.
function(csph_offline_gtest)
  set(src "/usr/src/googletest")
  if(NOT EXISTS "${src}/CMakeLists.txt")
    message(FATAL_ERROR "CSPH: ${src} not found; install Debian's googletest package "
            "(tools/setup-debian.sh does).")
  endif()
  set(stage "${CMAKE_BINARY_DIR}/csph-gtest")
  set(tarball "${stage}/googletest-debian.tar.gz")
  if(NOT EXISTS "${tarball}")
    file(REMOVE_RECURSE "${stage}")
    file(MAKE_DIRECTORY "${stage}")
    file(COPY "${src}/" DESTINATION "${stage}/googletest-debian")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar czf "${tarball}" googletest-debian
                    WORKING_DIRECTORY "${stage}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "CSPH: could not pack googletest (rc ${rc})")
    endif()
  endif()
  file(SHA256 "${tarball}" sum)
  set(GTEST_URL "file://${tarball}" CACHE STRING "googletest tarball" FORCE)
  set(GTEST_SHA256 "${sum}" CACHE STRING "googletest tarball checksum" FORCE)
endfunction()
