# Dispersion analysis (FFT of the stencils on periodic lattices) and modal analysis (finite
# bodies) of the CSPH operators, on the package's LAMMPS-independent numerics headers and FFTW.
# doc/src/Howto_csph_dispersion.rst explains both.
find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_library(FFTW3_LIBRARY NAMES fftw3)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY)
  message(STATUS "CSPH: FFTW3 not found, tools/dispersion is not built")
  return()
endif()

add_library(csph_dispersion_numerics INTERFACE)
target_include_directories(csph_dispersion_numerics INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}"
                           "${CSPH_SOURCE_DIR}" "${FFTW3_INCLUDE_DIR}")
target_link_libraries(csph_dispersion_numerics INTERFACE Eigen3::Eigen "${FFTW3_LIBRARY}")
target_compile_features(csph_dispersion_numerics INTERFACE cxx_std_17)

foreach(tool csph_dispersion csph_modes)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE csph_dispersion_numerics)
endforeach()
