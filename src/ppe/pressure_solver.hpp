#pragma once
// PressureSolver: assembles and solves the pressure Poisson equation of Yang, Tang & Wan,
// eq. (8), once per step, as one distributed PETSc matrix over all ranks.
//
// Unknowns: every fluid and first-layer wall particle ("solvesPressure"), owned rows on each
// rank, numbered consecutively over the ranks by numberRows(). Dummies are no unknowns.
// Row of an interior particle i (eq. 6 with Dirichlet P = 0 at surface particles):
//     sum_j a_ij (P_i - P_j) = -rhs_i,   a_ij = 2D/(n0 lambda) W(r_ij),
// over non-dummy neighbours j; surface neighbours contribute to the diagonal only. This is
// -(eq. 6) = -(eq. 8): symmetric positive definite, so CG applies. A surface particle keeps
// its row as a scaled identity row with zero right-hand side, so the row count does not change
// when particles reach or leave the surface.
//
// Solver: KSP with options prefix "ppe_", default CG + hypre BoomerAMG with HMIS coarsening,
// ext+i interpolation, P_max 4, one aggressive level, strong threshold 0.5; every -ppe_ksp_*
// and -ppe_pc_* option overrides these. Each solve starts from the particles' previous pressure.
// -ppe_setup_every N (default 1) keeps the preconditioner of one step for N solves.
#include "core/communicator.hpp"
#include "core/model_choices.hpp"
#include "mps/mps_operators.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <petscksp.h>

#include <string>
#include <vector>

namespace mps {

struct PressureSolveReport {
  int iterations = 0;
  double residual_norm = 0.0;
  int reason = 0;           ///< KSPConvergedReason
  std::string reason_name;  ///< e.g. "CONVERGED_RTOL"
  bool converged() const { return reason > 0; }
};

class PressureSolver {
public:
  PressureSolver(const Communicator &comm, const MpsOperators &operators);
  ~PressureSolver();
  PressureSolver(const PressureSolver &) = delete;
  PressureSolver &operator=(const PressureSolver &) = delete;

  /// Gives every owned pressure unknown its global row (dummies -1). Returns the global count.
  /// Ghost rows are then filled by a halo gather of ParticleSet::ppeRow().
  std::int64_t numberRows(ParticleSet &particles);

  /// Assembles the matrix for the particles' current positions and surface flags (owned and
  /// ghost), solves with right-hand side `rhs` (eq. 8, one entry per owned particle) and writes
  /// the owned pressures. Throws SimulationError if the solver does not converge.
  PressureSolveReport solve(ParticleSet &particles, const NeighborRows &wide, const std::vector<double> &rhs);

  /// The solver's options in effect (after -ppe_* options were applied), without the "ppe_"
  /// prefix: KSP and PC type, tolerances, the BoomerAMG settings mpslosh chooses, setup_every;
  /// and the -ppe_* options it has not read (PetscOptionsLeftGet).
  SolverSettings settings() const;

  /// The assembled matrix of the last solve (for tests); nullptr before the first.
  Mat matrix() const { return m_matrix; }
  /// Assembles without solving (tests).
  void assemble(const ParticleSet &particles, const NeighborRows &wide);

private:
  PetscErrorCode createSolver();
  PetscErrorCode querySettings(std::vector<SolverOption> &in_effect) const;
  PetscErrorCode assembleMatrix(const ParticleSet &particles, const NeighborRows &wide);
  PetscErrorCode solveSystem(ParticleSet &particles, const std::vector<double> &rhs, PressureSolveReport &report);

  Communicator m_comm;
  const MpsOperators &m_operators;
  double m_identity_scale;
  KSP m_ksp = nullptr;
  Mat m_matrix = nullptr;
  Vec m_rhs = nullptr, m_solution = nullptr;
  std::int64_t m_row_start = 0, m_local_rows = 0, m_global_rows = 0;
  std::vector<std::int32_t> m_row_particle; ///< local row -> particle index
  int m_setup_every = 1;         ///< -ppe_setup_every: preconditioner set up every so many solves
  int m_solves_since_setup = 0;
};

} // namespace mps
