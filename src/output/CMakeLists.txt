# Parallel HDF5 field output, its XDMF descriptor, and checkpoints. No physics, no PETSc.
pkg_check_modules(HDF5MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
add_library(mps_output hdf5_file.cpp field_writer.cpp xdmf_writer.cpp checkpoint_file.cpp)
target_link_libraries(mps_output PUBLIC mps_core mps_particles PkgConfig::HDF5MPI)
