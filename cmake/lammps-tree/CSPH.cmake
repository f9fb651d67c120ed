# CSPH package: needs the Eigen3 headers (3.3 or later).  Installed into a LAMMPS tree as
# cmake/Modules/Packages/CSPH.cmake by tools/install_into.py, which also lists CSPH among the
# packages whose module is included before the styles are registered.
# MACHDYN, when it is on, comes first and may have downloaded Eigen3 (LAMMPS::EIGEN3): use
# that copy then, so that the two packages compile against the same headers.
if(TARGET LAMMPS::EIGEN3)
  target_link_libraries(lammps PRIVATE LAMMPS::EIGEN3)
else()
  find_package(Eigen3 3.3 NO_MODULE)
  mark_as_advanced(Eigen3_DIR)
  if(NOT Eigen3_FOUND)
    message(FATAL_ERROR "The CSPH package needs Eigen3 (3.3 or later): install it (Debian: "
                        "libeigen3-dev) or set Eigen3_DIR to the folder of its Eigen3Config.cmake")
  endif()
  target_link_libraries(lammps PRIVATE Eigen3::Eigen)
endif()
