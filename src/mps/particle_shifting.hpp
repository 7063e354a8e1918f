#pragma once
// Particle shifting (issue 12): keeps the particle distribution regular without moving the free
// surface, after Lind, Xu, Stansby & Rogers (2012, J. Comput. Phys. 231, 1499-1523, eqs. 8-10,
// the smoothing length h taken as l0) in the MPS form of Duan, Koshizuka & Chen (2017):
//   dr_i = -A l0 |u_i| dt grad C_i,      grad C_i = D/n0 sum_j (r_j - r_i) W(r_ij) / |r_ij|^2,
// summed over the fluid neighbours and their mirror images in the tank walls, as eq. (10)'s F
// is (mps/mirror_planes.hpp): a uniform lattice next to a wall has grad C = 0, and the dry wall
// above the water line does not push surface particles off it. At a free-surface particle, and
// at a particle with a free-surface particle among its neighbours (where grad C points into the
// water only because the air holds no particles), the component along the normal
// n_i = F_i / |F_i| is removed, dr_i -= (dr_i . n_i) n_i, so that the layers under the surface
// are not pushed up through it; |dr_i| is capped at max_shift. The velocity is carried to
// the new position to first order, u_i += (dr_i . grad) u_i, with the MPS gradient over the fluid
// neighbours D/n0 sum_j (u_j - u_i) ((r_j - r_i) . dr_i) W(r_ij) / |r_ij|^2. The pressure is not
// corrected: the next step solves it anew. No MPI, no PETSc.
#include "core/vec3.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <vector>

namespace mps {

class MpsOperators;

struct ShiftingModel {
  double coefficient = 0.0; ///< A of Lind et al. (mps.shifting); 0 = off
  double max_shift = 0.0;   ///< m, the largest shift of one step
};

/// grad C_i of fluid particle i (1/m), over the fluid neighbours in its narrow row and their images.
Vec3 concentrationGradient(const MpsOperators &operators, const std::vector<Vec3> &x,
                           const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                           const Vec3 &tank_size);

/// Fluid particle i is on the free surface or has a free-surface particle among the fluid
/// neighbours of its narrow row.
bool nearFreeSurface(const std::vector<ParticleKind> &kind, const std::vector<std::uint8_t> &surface,
                     const NeighborRows &narrow, std::size_t i);

/// dr_i from grad C_i, the particle's speed and the step's dt; at or next to the free surface
/// (surface true) without its component along the unit outward normal.
Vec3 shiftDisplacement(const ShiftingModel &model, double spacing, const Vec3 &concentration_gradient, double speed,
                       double dt, bool surface, const Vec3 &normal);

/// (dr . grad) u_i over the fluid neighbours of i: the velocity change that moves u_i with the shift.
Vec3 shiftedVelocityChange(const MpsOperators &operators, const std::vector<Vec3> &x, const std::vector<Vec3> &u,
                           const std::vector<ParticleKind> &kind, const NeighborRows &narrow, std::size_t i,
                           const Vec3 &shift);

} // namespace mps
