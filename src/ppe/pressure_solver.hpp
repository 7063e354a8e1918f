#pragma once
// PressureSolver: assembles and solves the pressure Poisson equation of Yang, Tang & Wan,
// eq. (8), once per step, as one distributed PETSc matrix over all ranks.
//
// Unknowns: every fluid and every wet first-layer wall particle (one with neighbour rows), owned rows on each
// rank, numbered consecutively over the ranks by numberRows(). Dummies are no unknowns.
// Row of an interior particle i (eq. 6 with Dirichlet pressures at surface particles):
//     sum_j a_ij (P_i - P_j) = -rhs_i,   a_ij = 2D/(n0 lambda) W(r_ij),
// over non-dummy neighbours j; surface neighbours contribute to the diagonal only (their known
// pressure is in rhs_i, MpsOperators::knownLaplacian). This is -(eq. 6) = -(eq. 8): symmetric
// positive definite, so CG applies. A surface particle keeps its row as a scaled identity row
// whose right-hand side gives the pressure it carries (0, or mps.surface_condition half_layer's),
// so the row count does not change when particles reach or leave the surface.
// A cluster of interior rows that reaches no surface particle (a clump of fluid and wet wall
// particles cut off from the water, its number density made up by the wall and dummy
// particles around it) would make the matrix singular: its pressure is fixed only up to a
// constant, and its right-hand side seldom sums to zero, so CG diverges or BoomerAMG cannot be
// set up. Such a cluster, found within one rank's rows, is held at P = 0 as a free surface is
// (pinFloatingClusters); one that spans ranks is not found. "Reaches" counts strong couplings
// only, in algebraic multigrid's sense (Ruge & Stueben 1987, "Algebraic multigrid", in
// Multigrid Methods, SIAM, section 4.1: j strongly influences i if a_ij >= theta max_k a_ik),
// with theta = kStrongCoupling: a film of two particles climbing a wall, which reaches the water
// only through one pair at 2.098 l0 (W = 0.001 against 4 inside the film), is near-singular, and
// its solution there was 1.4e7 Pa (SPHERIC in 2D with shifting, t = 3.235 s); a drop pressed
// against a wall whose one strong link to the water was 0.002 of its strongest took 2.5e5 Pa. The couplings of
// the rows around a held cluster to it move to their diagonals (P = 0 there): symmetric still.
//
// Solver: KSP with options prefix "ppe_", default CG + hypre BoomerAMG with HMIS coarsening,
// ext+i interpolation, P_max 4, one aggressive level, strong threshold 0.5, l1-Gauss-Seidel
// smoothing (forward down, backward up); every -ppe_ksp_* and -ppe_pc_* option overrides these.
// BoomerAMG is built on eq. (6) at the gradient radius over the same unknowns
// (-ppe_amg_stencil narrow, the default; wide: on the matrix itself); the matrix is PETSc AIJ
// made from this rank's rows without a copy (-ppe_mat_type aij, the default; hypre: hypre's IJ
// format). Each solve starts from the particles' previous pressure. -ppe_setup_every N
// (default 1) keeps the preconditioner of one step for N solves while no rank's row count changes.
#include "core/communicator.hpp"
#include "core/model_choices.hpp"
#include "mps/mps_operators.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_set.hpp"

#include <petscksp.h>

#include <string>
#include <vector>

namespace mps {

/// The mixed source of eq. (8), consistent for any sequence of steps (ARCHITECTURE.md):
///   (1 - gamma) rho div(a) - gamma rho / tau^2 (n* - n0) / n0,
/// with a the rate whose divergence the step removes and tau a fixed time scale; at a constant
/// dt (a = u*/dt, tau = dt) it is the paper's (1 - gamma) rho/dt div u* - gamma rho/dt^2 (n* - n0)/n0.
/// With `compression_only` the density term acts where n* > n0 only
/// (mps.density_compression_only): the deficit of a row under the free surface is the kernel's
/// truncation, not an expansion, and with negative pressure clamped an expansion cannot be
/// pulled back by pressure anyway.
struct MixedSource {
  double density = 0.0, gamma = 0.0, time_scale = 0.0, n0 = 0.0;
  bool compression_only = false;
  double operator()(double rate_divergence, double number_density) const {
    const double excess = number_density - n0;
    const double compression = compression_only && excess < 0 ? 0.0 : excess;
    return (1.0 - gamma) * density * rate_divergence - gamma * density / (time_scale * time_scale) * compression / n0;
  }
};

struct PressureSolveReport {
  int iterations = 0;
  double residual_norm = 0.0;
  int reason = 0;           ///< KSPConvergedReason
  std::string reason_name;  ///< e.g. "CONVERGED_RTOL"
  int solve_error = 0;      ///< the PETSc error code KSPSolve returned on any rank (0: none)
  std::int64_t floating_rows = 0; ///< this rank's rows of clusters without a surface held at P = 0 (the step's
                                  ///< figures sum it over the ranks with the others)
  bool converged() const { return solve_error == 0 && reason > 0; }
};

class PressureSolver {
public:
  PressureSolver(const Communicator &comm, const MpsOperators &operators);
  ~PressureSolver();
  PressureSolver(const PressureSolver &) = delete;
  PressureSolver &operator=(const PressureSolver &) = delete;

  /// Gives every owned pressure unknown its global row (dummies -1). Returns the global count.
  /// Ghost rows are then filled by a halo gather of ParticleSet::ppeRow().
  /// Walls without neighbour rows (dry: no fluid within reach) are no unknowns; their pressure is set to 0.
  std::int64_t numberRows(ParticleSet &particles, const NeighborList &lists);

  /// Assembles the matrix for the particles' current positions and surface flags (owned and
  /// ghost), solves with right-hand side `rhs` (eq. 8, one entry per owned particle) and writes
  /// the owned pressures; a surface particle keeps the pressure it carries. Throws SimulationError if the solver does not converge.
  PressureSolveReport solve(ParticleSet &particles, const NeighborList &lists, const std::vector<double> &rhs);

  /// The solver's options in effect (after -ppe_* options were applied), without the "ppe_"
  /// prefix: KSP and PC type, tolerances, the BoomerAMG settings mpslosh chooses, setup_every;
  /// and the -ppe_* options it has not read (PetscOptionsLeftGet).
  SolverSettings settings() const;

  /// With mps.surface_condition completed or half_layer, dry wall neighbours are no entries of
  /// a row (MpsOperators::knownLaplacian completes them on the right-hand side).
  void setCompleteRows(bool complete) { m_complete_rows = complete; }

  /// The assembled matrix of the last solve (for tests); nullptr before the first.
  Mat matrix() const { return m_matrix; }
  /// Assembles without solving (tests).
  void assemble(const ParticleSet &particles, const NeighborList &lists);

private:
  PetscErrorCode createSolver();
  PetscErrorCode querySettings(std::vector<SolverOption> &in_effect) const;
  /// This rank's rows of a matrix in compressed-row form, split into the diagonal block
  /// (columns of this rank's unknowns, numbered locally) and the off-diagonal block (global
  /// numbers), each row part sorted: the layout of MatCreateMPIAIJWithSplitArrays.
  struct LocalRows {
    std::vector<PetscInt> offset, columns, off_offset, off_columns;
    std::vector<PetscScalar> values, off_values;
    /// per row: a surface row, or one strongly coupled to a surface neighbour, or one coupled to
    /// another rank's rows: any of them anchors its cluster
    std::vector<char> anchored;
    std::vector<PetscScalar> strong; ///< per row: the smallest coupling that counts as strong
    std::vector<char> pinned;        ///< per row: held at P = 0 by pinFloatingClusters
    void clear();
  };
  /// The local rows of eq. (6) with coefficient scale W(r) over `neighbors`.
  void emitRows(const ParticleSet &particles, const NeighborRows &neighbors, const KernelWeight &weight, double scale,
                LocalRows &out) const;
  PetscErrorCode createMatrix(LocalRows &rows, Mat &matrix);
  static void sortRow(PetscInt *columns, PetscScalar *values, PetscInt count);
  /// Rewrites the rows of every cluster of `rows` (rows joined by their strong local couplings)
  /// that no anchored row reaches into scaled identity rows (P = 0) and marks them in
  /// `rows.pinned`; the other rows' (weak) couplings to them are set to 0, so that the matrix stays
  /// symmetric. Returns their number.
  std::int64_t pinFloatingClusters(LocalRows &rows) const;
  PetscErrorCode assembleMatrix(const ParticleSet &particles, const NeighborList &lists);
  PetscErrorCode solveSystem(ParticleSet &particles, const std::vector<double> &rhs, bool relayout, bool reuse,
                             PressureSolveReport &report);
  /// After a KSPSolve that failed inside hypre: clear hypre's error flag and release the preconditioner.
  void releaseFailedPreconditioner();

  Communicator m_comm;
  const MpsOperators &m_operators;
  /// eq. (6) at the gradient radius: the operator BoomerAMG is built on with -ppe_amg_stencil narrow
  MpsOperators m_narrow_laplacian;
  bool m_amg_narrow = false;
  Mat m_preconditioning_matrix = nullptr;
  LocalRows m_wide_rows, m_narrow_rows; ///< the arrays of m_matrix and m_preconditioning_matrix (AIJ)
  std::int64_t m_floating_rows = 0;     ///< this rank's pinned rows of m_matrix at the last assembly
  double m_identity_scale;
  KSP m_ksp = nullptr;
  Mat m_matrix = nullptr;
  Vec m_rhs = nullptr, m_solution = nullptr;
  std::int64_t m_row_start = 0, m_local_rows = 0, m_global_rows = 0;
  std::vector<std::int32_t> m_row_particle; ///< local row -> particle index
  std::int64_t m_vector_rows = -1;          ///< local size of m_rhs and m_solution
  std::string m_matrix_type;                ///< -ppe_mat_type: hypre (default) or aij
  PetscLogEvent m_assembly_event = 0;
  int m_setup_every = 1;         ///< -ppe_setup_every: preconditioner set up every so many solves
  int m_solves_since_setup = 0;
  bool m_complete_rows = false; ///< setCompleteRows
};

} // namespace mps
