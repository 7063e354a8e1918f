# The only module that moves particle data between ranks (MPI point-to-point).
add_library(mps_parallel cell_decomposition.cpp cell_partition.cpp halo_plan.cpp load_balancer.cpp migration_plan.cpp
            neighbor_exchange.cpp)
target_link_libraries(mps_parallel PUBLIC mps_core mps_particles PRIVATE metis)
