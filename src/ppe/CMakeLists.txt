# The pressure Poisson equation: the only module that talks to PETSc's Mat/Vec/KSP.
add_library(mps_ppe pressure_solver.cpp)
# hypre itself (PETSc's BoomerAMG) only to clear its error flag after a failed setup
find_path(HYPRE_INCLUDE_DIR HYPRE_utilities.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)
target_include_directories(mps_ppe PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(mps_ppe PUBLIC mps_core mps_particles mps_neighbor mps_mps PkgConfig::PETSc PRIVATE ${HYPRE_LIBRARY})
