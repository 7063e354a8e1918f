# MPS operators: kernel, reference densities, number density, gradient, divergence, Laplacian,
# free-surface detection. Pure computation: no MPI, no PETSc, no I/O.
add_library(mps_mps reference_density.cpp mps_operators.cpp free_surface.cpp)
target_link_libraries(mps_mps PUBLIC mps_core mps_particles mps_neighbor)
