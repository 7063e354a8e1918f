# Tests: unit (serial Catch2), mpi (Catch2 under mpirun -np 2), regression (the executable on
# small cases, checked against analytic or stored values), python (scripts/mpslosh_py, also
# labelled unit). Labels: unit, mpi, regression, python.
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_library(mps_test_main STATIC catch_petsc_main.cpp)
target_include_directories(mps_test_main PUBLIC ${CATCH2_INCLUDE_DIR})
target_link_libraries(mps_test_main PUBLIC MPI::MPI_CXX PkgConfig::PETSc mps_warnings)

set(MPS_MPIRUN ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
set(MPS_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

add_subdirectory(unit)
add_subdirectory(mpi)
add_subdirectory(regression)
add_subdirectory(slurm)
add_subdirectory(python)
