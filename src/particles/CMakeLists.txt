add_library(mps_particles particle_set.cpp cell_grid.cpp)
target_link_libraries(mps_particles PUBLIC mps_core)
