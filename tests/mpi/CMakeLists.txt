function(mps_mpi_test name ranks)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_link_libraries(${name} PRIVATE mps_test_main ${ARGN})
  add_test(NAME mpi-np${ranks}-${name} COMMAND ${MPS_MPIRUN} ${ranks} $<TARGET_FILE:${name}>)
  set_tests_properties(mpi-np${ranks}-${name} PROPERTIES LABELS mpi ENVIRONMENT "${MPS_TEST_ENV}" PROCESSORS ${ranks})
endfunction()

mps_mpi_test(test_halo_exchange 2 mps_parallel mps_motion mps_neighbor)

add_test(NAME mpi-np3-test_halo_exchange COMMAND ${MPS_MPIRUN} 3 $<TARGET_FILE:test_halo_exchange>)
set_tests_properties(mpi-np3-test_halo_exchange PROPERTIES LABELS mpi ENVIRONMENT "${MPS_TEST_ENV}" PROCESSORS 2)

add_test(NAME mpi-np4-test_halo_exchange COMMAND ${MPS_MPIRUN} 4 $<TARGET_FILE:test_halo_exchange>)
set_tests_properties(mpi-np4-test_halo_exchange PROPERTIES LABELS mpi ENVIRONMENT "${MPS_TEST_ENV}" PROCESSORS 2)

mps_mpi_test(test_field_output 2 mps_output mps_parallel mps_motion)
mps_mpi_test(test_ppe_matrix 2 mps_ppe mps_parallel mps_motion mps_neighbor)
