# MPS operators: kernel, reference densities, number density, gradient, divergence, Laplacian,
# free-surface detection, particle shifting. Pure computation: no MPI, no PETSc, no I/O.
add_library(mps_mps reference_density.cpp mps_operators.cpp free_surface.cpp particle_shifting.cpp)
target_link_libraries(mps_mps PUBLIC mps_core mps_particles mps_neighbor)
