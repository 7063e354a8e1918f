# The pressure Poisson equation: the only module that talks to PETSc's Mat/Vec/KSP.
add_library(mps_ppe pressure_solver.cpp)
target_link_libraries(mps_ppe PUBLIC mps_core mps_particles mps_neighbor mps_mps PkgConfig::PETSc)
