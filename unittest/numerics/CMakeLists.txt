# Unit tests of the LAMMPS-independent CSPH numerics headers (kernel, corrections, Hessian,
# materials).
# Pure googletest executables: they include the headers from src/CSPH and need only Eigen.

# googletest: prefer the targets of LAMMPS's bundled googletest (unittest/ of the LAMMPS tree
# defines gtest_main and the aliases GTest::GTest/GTest::GMock/GTest::GTestMain), else the
# system package.
if(TARGET gtest_main)
  set(_csph_gtest_main gtest_main)
elseif(TARGET GTest::gtest_main)
  set(_csph_gtest_main GTest::gtest_main)
elseif(TARGET GTest::GTestMain)
  set(_csph_gtest_main GTest::GTestMain)
else()
  find_package(GTest REQUIRED)
  if(TARGET GTest::gtest_main)
    set(_csph_gtest_main GTest::gtest_main)
  else()
    set(_csph_gtest_main GTest::Main)
  endif()
endif()

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

set(_csph_numerics_include "${CMAKE_SOURCE_DIR}/src/CSPH")

set(_csph_numerics_tests)
foreach(_name kernel correction hessian material hourglass plasticity convected
              symmetric_functions contact)
  set(_target test_csph_${_name})
  list(APPEND _csph_numerics_tests ${_target})
  add_executable(${_target} ${_target}.cpp)
  target_compile_features(${_target} PRIVATE cxx_std_17)
  target_include_directories(${_target} PRIVATE "${_csph_numerics_include}")
  target_link_libraries(${_target} PRIVATE ${_csph_gtest_main} Eigen3::Eigen)
  add_test(NAME CSPH:numerics:${_name} COMMAND ${_target})
  set_tests_properties(CSPH:numerics:${_name} PROPERTIES LABELS csph)
endforeach()
# for the target csph-tests of unittest/CMakeLists.txt, which builds all that the suite runs
set(CSPH_NUMERICS_TESTS ${_csph_numerics_tests} PARENT_SCOPE)

# the dispersion analysis of tools/dispersion, where FFTW was found
if(TARGET csph_dispersion_numerics)
  add_executable(test_csph_dispersion test_csph_dispersion.cpp)
  target_link_libraries(test_csph_dispersion PRIVATE ${_csph_gtest_main} csph_dispersion_numerics)
  add_test(NAME CSPH:numerics:dispersion COMMAND test_csph_dispersion)
  set_tests_properties(CSPH:numerics:dispersion PROPERTIES LABELS csph)
endif()
