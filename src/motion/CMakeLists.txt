# Tank motion (prescribed 6-DOF kinematics) and the tank's particle lattice in the tank frame.
add_library(mps_motion tank_motion.cpp cubic_spline.cpp tank_lattice.cpp)
target_link_libraries(mps_motion PUBLIC mps_core mps_config mps_particles)
