# CSPH tests: LAMMPS-independent numerics, physics through a LAMMPS instance, LAMMPS's own
# force-style harness on the CSPH styles, examples against analytic solutions, and MPI.
# All carry the label "csph": ctest -L csph.

set(CSPH_TEST_ENV "LAMMPS_POTENTIALS=${CMAKE_SOURCE_DIR}/potentials" "OMP_NUM_THREADS=1"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")

function(csph_add_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS csph ENVIRONMENT "${CSPH_TEST_ENV}")
endfunction()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/numerics/CMakeLists.txt")
  add_subdirectory(numerics)
endif()

# physics through LAMMPS
foreach(name tlsph ulsph errors pair_contact)
  add_executable(test_csph_${name} physics/test_csph_${name}.cpp physics/csph_test_main.cpp)
  target_link_libraries(test_csph_${name} PRIVATE lammps GTest::GTest Eigen3::Eigen)
  target_include_directories(test_csph_${name} PRIVATE physics ${CMAKE_SOURCE_DIR}/src/CSPH)
  csph_add_test(CSPH:physics:${name} test_csph_${name})
endforeach()

# LAMMPS's force-style harness
set(CSPH_HARNESS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/force-styles/tests")
file(GLOB CSPH_PAIR_YAML CONFIGURE_DEPENDS "${CSPH_HARNESS_DIR}/manybody-pair-*.yaml")
foreach(yaml ${CSPH_PAIR_YAML})
  get_filename_component(name ${yaml} NAME_WE)
  csph_add_test(CSPH:harness:${name} test_pair_style ${yaml} -d ${CSPH_HARNESS_DIR})
endforeach()
file(GLOB CSPH_FIX_YAML CONFIGURE_DEPENDS "${CSPH_HARNESS_DIR}/fix-timestep-*.yaml")
foreach(yaml ${CSPH_FIX_YAML})
  get_filename_component(name ${yaml} NAME_WE)
  csph_add_test(CSPH:harness:${name} test_fix_timestep ${yaml} -d ${CSPH_HARNESS_DIR})
endforeach()

# whole runs: examples against analytic solutions, MPI rank-count invariance
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec)
set(CSPH_PYTHON /usr/bin/python3)
csph_add_test(CSPH:example:bar1d_convergence_and_formulations ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_bar1d.py $<TARGET_FILE:lmp>
              ${CMAKE_SOURCE_DIR}/examples/bar1d)
csph_add_test(CSPH:example:consistent_layouts ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_layouts.py $<TARGET_FILE:lmp>
              ${CMAKE_SOURCE_DIR})
csph_add_test(CSPH:example:taylor_bar_against_reference ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_taylor.py $<TARGET_FILE:lmp>
              ${CMAKE_SOURCE_DIR}/examples/taylor_bar)
csph_add_test(CSPH:example:no_locking_tube_and_cook ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_locking.py $<TARGET_FILE:lmp>
              ${CMAKE_SOURCE_DIR}/examples)
csph_add_test(CSPH:example:simple_shear_flow_stress ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_simple_shear.py $<TARGET_FILE:lmp>
              ${CMAKE_SOURCE_DIR}/examples/simple_shear)
csph_add_test(CSPH:example:integration_correction ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_integration_correction.py
              ${CMAKE_SOURCE_DIR}/examples/flow_round)
csph_add_test(CSPH:example:packing_measures ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_packing_measures.py
              ${CMAKE_SOURCE_DIR}/examples/flow_round)
csph_add_test(CSPH:mpi:cylinder_ranks_restart_rotation ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_cylinder.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/examples/cylinder
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.cylinder_continue)
csph_add_test(CSPH:mpi:kill_and_resume ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_kill_restart.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/examples/cylinder
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.cylinder_continue)
csph_add_test(CSPH:mpi:partner_beyond_ghost_cutoff ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_errors_mpi.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp>)
csph_add_test(CSPH:mpi:contact_rings_ranks_restart ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_contact.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/examples/rings/in.rings
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.rings_continue)
csph_add_test(CSPH:mpi:hybrid_wall_contact ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_hybrid.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.hybrid)
if(TARGET csph_modes)
  csph_add_test(CSPH:example:bar1d_stability_limit ${CSPH_PYTHON}
                ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_stability_limit.py $<TARGET_FILE:csph_modes>
                $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/examples/bar1d)
endif()
if(BUILD_OMP AND PKG_OPENMP)
  csph_add_test(CSPH:omp:threads_equal_serial ${CSPH_PYTHON}
                ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_omp.py ${MPIEXEC_PROGRAM}
                $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.rank_invariance)
endif()
csph_add_test(CSPH:mpi:flow_round_ranks_restart ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_flow_round.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/examples/flow_round)
# CSPH driven from LAMMPS's Python module, with the environment that tools/csph python sources
csph_add_test(CSPH:python:bar_from_python ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_python.py ${CMAKE_SOURCE_DIR}/examples/bar1d)
set_tests_properties(CSPH:python:bar_from_python PROPERTIES
                     ENVIRONMENT "${CSPH_TEST_ENV};${CSPH_PYTHON_ENV}")
csph_add_test(CSPH:mpi:rank_invariance ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_rank_invariance.py ${MPIEXEC_PROGRAM}
              $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/runs/in.rank_invariance)
csph_add_test(CSPH:style:include_layers ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_layers.py ${CMAKE_SOURCE_DIR})
csph_add_test(CSPH:style:code_shape ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_code_shape.py ${CMAKE_SOURCE_DIR})

# CSPH put into a copy of the pinned LAMMPS tree by tools/install_into.py: LAMMPS's checks of a
# contribution on it, and LAMMPS's own CMake build running the bar (plus make yes-/no-csph).
# The stock tree and its build stay in one place, so that a rerun hits ccache; a cold build
# (434 objects, OPENMP's 52 included) took 5 minutes on 2 cores, and it uses every core.
csph_add_test(CSPH:stock:lammps_checks ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_lammps_checks.py ${LAMMPS_SOURCE_DIR}
              ${CMAKE_BINARY_DIR}/lammps-checks)
csph_add_test(CSPH:stock:cmake_build_bar ${CSPH_PYTHON}
              ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_stock_tree.py ${LAMMPS_SOURCE_DIR}
              ${CMAKE_BINARY_DIR}/stock-tree)
set_tests_properties(CSPH:stock:lammps_checks PROPERTIES TIMEOUT 300)
set_tests_properties(CSPH:stock:cmake_build_bar PROPERTIES TIMEOUT 2400 RUN_SERIAL TRUE)

# everything the suite runs, so that one build target prepares it
add_custom_target(csph-tests)
add_dependencies(csph-tests lmp test_pair_style test_fix_timestep)
foreach(name tlsph ulsph errors pair_contact)
  add_dependencies(csph-tests test_csph_${name})
endforeach()
if(CSPH_NUMERICS_TESTS)
  add_dependencies(csph-tests ${CSPH_NUMERICS_TESTS})
endif()
if(TARGET test_csph_dispersion)
  add_dependencies(csph-tests csph_dispersion csph_modes test_csph_dispersion)
endif()
