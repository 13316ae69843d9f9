# MPI tests, registered with their rank count in the name (deal.II style: _mpirunN).
# pressure_mpirun1 writes the 1-rank pressure and viscosity solutions; pressure_mpirun2
# solves the same systems on 2 ranks and compares (fixture: the 1-rank run always goes
# first).
add_executable(capillary_mpi_tests test_pressure_ranks.cpp)
target_link_libraries(capillary_mpi_tests PRIVATE capillary GTest::gtest)

set(_ref ${CMAKE_CURRENT_BINARY_DIR}/pressure)  # stem of the solution files
set(_opts -pressure_ksp_norm_type unpreconditioned -viscosity_ksp_norm_type unpreconditioned)
set(_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1)
add_test(NAME pressure_mpirun1
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 --oversubscribe
          $<TARGET_FILE:capillary_mpi_tests> --write=${_ref} ${_opts})
add_test(NAME pressure_mpirun2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:capillary_mpi_tests> --compare=${_ref} ${_opts})
set_tests_properties(pressure_mpirun1 PROPERTIES LABELS mpi ENVIRONMENT "${_env}"
  FIXTURES_SETUP pressure_1rank TIMEOUT 300)
set_tests_properties(pressure_mpirun2 PROPERTIES LABELS mpi ENVIRONMENT "${_env}"
  FIXTURES_REQUIRED pressure_1rank PROCESSORS 2 TIMEOUT 300)
