# Tests: unit (serial Catch2), mpi (Catch2 under mpirun -np 2), regression (the executable on
# small cases, checked against analytic or stored values), python (scripts/mpslosh_py, also
# labelled unit). Labels: unit, mpi, regression, python.
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_library(mps_test_main STATIC catch_petsc_main.cpp)
target_include_directories(mps_test_main PUBLIC ${CATCH2_INCLUDE_DIR})
target_link_libraries(mps_test_main PUBLIC MPI::MPI_CXX PkgConfig::PETSc mps_warnings)

set(MPS_MPIRUN ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
set(MPS_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")

add_subdirectory(unit)
add_subdirectory(mpi)
add_subdirectory(regression)
add_subdirectory(slurm)
add_subdirectory(python)

# docs/case-file.md's table of case keys is generated from the key table (src/config/case_key.cpp) by
# `mpslosh -print_case_keys markdown` and must equal it (--update rewrites it).
add_test(NAME case-file-keys
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/check_readme_keys.py
                 --exe $<TARGET_FILE:mpslosh> --readme ${PROJECT_SOURCE_DIR}/docs/case-file.md)
set_tests_properties(case-file-keys PROPERTIES LABELS unit ENVIRONMENT "${MPS_TEST_ENV}")

# `mpslosh CASE -help` lists every case key and mpslosh's solver options, then ends without a step or a file.
add_test(NAME help-lists-options
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/check_help.py --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${CMAKE_BINARY_DIR}/help_run)
set_tests_properties(help-lists-options PROPERTIES LABELS unit ENVIRONMENT "${MPS_TEST_ENV}")

# scripts/estimate.py keeps a copy of the defaults it needs (it plans runs without the executable):
# each must equal the key table's (`mpslosh -print_case_keys json`).
add_test(NAME estimate-defaults
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/check_estimate_defaults.py --exe $<TARGET_FILE:mpslosh>)
set_tests_properties(estimate-defaults PROPERTIES LABELS unit ENVIRONMENT "${MPS_TEST_ENV}")
