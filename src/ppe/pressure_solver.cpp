#include "ppe/pressure_solver.hpp"

#include "core/error.hpp"
#include "core/petsc_check.hpp"
#include <HYPRE_utilities.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

namespace mps {

namespace {

/// theta of the strong couplings that join a cluster to the surface (pressure_solver.hpp): a
/// cluster joined by weaker ones only would take up to 1/theta times the pressure its
/// right-hand side needs. On a still lattice at re = 2.1 l0 the weakest coupling, at 2 l0, is
/// 0.045 of the strongest (at l0): every lattice coupling stays strong; next to a pair at l0, one
/// beyond 2.077 l0 is weak. At the paper's 4.01 l0 the lattice's couplings beyond 3.89 l0 are
/// weak next to those at l0, but every row of the water reaches the surface through strong ones.
constexpr double kStrongCoupling = 0.01;

/// BoomerAMG settings that suit 3D particle Laplacians (docs/performance.md); set only where
/// the user gave none, so every one stays overridable.
const char *const kHypreDefaults[][2] = {
    {"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"},
    {"-ppe_pc_hypre_boomeramg_interp_type", "ext+i"},
    {"-ppe_pc_hypre_boomeramg_P_max", "4"},
    {"-ppe_pc_hypre_boomeramg_agg_nl", "1"},
    {"-ppe_pc_hypre_boomeramg_strong_threshold", "0.5"},
    // one forward sweep down, one backward up: symmetric (CG-safe), half the fine-level work of
    // PETSc's default symmetric hybrid Gauss-Seidel on both legs (docs/performance.md)
    {"-ppe_pc_hypre_boomeramg_relax_type_down", "l1-Gauss-Seidel"},
    {"-ppe_pc_hypre_boomeramg_relax_type_up", "backward-l1-Gauss-Seidel"},
};

PetscErrorCode setDefaultOption(const char *name, const char *value) {
  PetscBool set = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, name, &set));
  if (!set) PetscCall(PetscOptionsSetValue(nullptr, name, value));
  PetscFunctionReturn(0);
}

std::string numberText(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

/// The -ppe_* options nobody has read yet, without the prefix.
PetscErrorCode unreadOptions(std::vector<std::string> &unread) {
  PetscInt count = 0;
  char **names = nullptr, **values = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(nullptr, &count, &names, &values));
  for (PetscInt i = 0; i < count; ++i)
    if (std::strncmp(names[i], "ppe_", 4) == 0) unread.push_back(names[i] + 4);
  PetscCall(PetscOptionsLeftRestore(nullptr, &count, &names, &values));
  PetscFunctionReturn(0);
}

} // namespace

PressureSolver::PressureSolver(const Communicator &comm, const MpsOperators &operators)
    : m_comm(comm), m_operators(operators),
      m_narrow_laplacian(operators.spacing(), operators.gradientWeight().re, operators.gradientWeight().re),
      m_identity_scale(2.0 * operators.dimensions() / operators.reference().lambda) {
  throwOnPetscError(createSolver(), "PressureSolver: creating the KSP");
}

PressureSolver::~PressureSolver() {
  MatDestroy(&m_matrix);
  MatDestroy(&m_preconditioning_matrix);
  VecDestroy(&m_rhs);
  VecDestroy(&m_solution);
  KSPDestroy(&m_ksp);
}

PetscErrorCode PressureSolver::createSolver() {
  PC pc;
  PetscFunctionBeginUser;
  PetscCall(KSPCreate(m_comm.raw(), &m_ksp));
  PetscCall(KSPSetOptionsPrefix(m_ksp, "ppe_"));
  PetscCall(KSPSetType(m_ksp, KSPCG));
  PetscCall(KSPGetPC(m_ksp, &pc));
  PetscCall(PCSetType(pc, PCHYPRE));
  PetscCall(PCHYPRESetType(pc, "boomeramg"));
  PetscCall(KSPSetTolerances(m_ksp, 1e-8, 1e-50, PETSC_DEFAULT, 1000));
  PetscCall(KSPSetInitialGuessNonzero(m_ksp, PETSC_TRUE));
  for (const auto &option : kHypreDefaults) PetscCall(setDefaultOption(option[0], option[1]));
  PetscCall(KSPSetFromOptions(m_ksp));
  PetscCall(PetscLogEventRegister("PPEAssembly", MAT_CLASSID, &m_assembly_event));
  // mpslosh's own ppe_ options, registered so that -help lists them with their defaults
  // (the choices' lists are core/model_choices.hpp's, MATAIJ and MATHYPRE by name)
  PetscInt matrix_type = 0, stencil = 0, setup_every = 1;
  PetscOptionsBegin(m_comm.raw(), "ppe_", "mpslosh pressure solver (eq. 8)", nullptr);
  PetscCall(PetscOptionsEList("-mat_type", "the PPE matrix: PETSc AIJ from this rank's rows without a copy, or hypre IJ",
                              nullptr, kPpeMatrixTypes, 2, kPpeMatrixTypes[0], &matrix_type, nullptr));
  PetscCall(PetscOptionsEList("-amg_stencil", "BoomerAMG built on eq. (6) at the gradient radius (narrow) or on the "
                              "matrix itself (wide)", nullptr, kPpeAmgStencils, 2, kPpeAmgStencils[0], &stencil, nullptr));
  PetscCall(PetscOptionsInt("-setup_every", "keep the AMG set-up for this many solves while no rank's rows change",
                            nullptr, setup_every, &setup_every, nullptr));
  PetscOptionsEnd();
  m_matrix_type = kPpeMatrixTypes[matrix_type];
  // at re_laplacian = re_gradient the narrow operator is the matrix itself: no second one
  m_amg_narrow = stencil == 0 && m_operators.laplacianWeight().re > m_operators.gradientWeight().re * (1 + 1e-12);
  PetscCheck(setup_every >= 1, m_comm.raw(), PETSC_ERR_ARG_OUTOFRANGE, "-ppe_setup_every must be at least 1");
  m_setup_every = static_cast<int>(setup_every);
  PetscFunctionReturn(0);
}

SolverSettings PressureSolver::settings() const {
  SolverSettings out;
  throwOnPetscError(querySettings(out.in_effect), "PressureSolver: querying the KSP");
  throwOnPetscError(unreadOptions(out.unread), "PressureSolver: PetscOptionsLeftGet");
  return out;
}

PetscErrorCode PressureSolver::querySettings(std::vector<SolverOption> &out) const {
  KSPType ksp_type;
  PC pc;
  PCType pc_type;
  PetscReal rtol, abstol, divtol;
  PetscInt max_it;
  PetscBool nonzero;
  PetscFunctionBeginUser;
  PetscCall(KSPGetType(m_ksp, &ksp_type));
  PetscCall(KSPGetTolerances(m_ksp, &rtol, &abstol, &divtol, &max_it));
  PetscCall(KSPGetInitialGuessNonzero(m_ksp, &nonzero));
  PetscCall(KSPGetPC(m_ksp, &pc));
  PetscCall(PCGetType(pc, &pc_type));
  out = {{"ksp_type", ksp_type},         {"ksp_rtol", numberText(rtol)},
         {"ksp_atol", numberText(abstol)}, {"ksp_divtol", numberText(divtol)},
         {"ksp_max_it", std::to_string(max_it)}, {"ksp_initial_guess_nonzero", nonzero ? "true" : "false"},
         {"pc_type", pc_type}};
  if (std::strcmp(pc_type, PCHYPRE) == 0) {
    const char *hypre_type = nullptr;
    PetscCall(PCHYPREGetType(pc, &hypre_type));
    out.push_back({"pc_hypre_type", hypre_type ? hypre_type : ""});
    for (const auto &option : kHypreDefaults) {
      char value[256] = {0};
      PetscBool set = PETSC_FALSE;
      PetscCall(PetscOptionsGetString(nullptr, nullptr, option[0], value, sizeof value, &set));
      if (set) out.push_back({option[0] + std::strlen("-ppe_"), value});
    }
  }
  out.push_back({"mat_type", m_matrix_type});
  out.push_back({"amg_stencil", m_amg_narrow ? "narrow" : "wide"});
  out.push_back({"setup_every", std::to_string(m_setup_every)});
  PetscFunctionReturn(0);
}

std::int64_t PressureSolver::numberRows(ParticleSet &particles, const NeighborList &lists) {
  // unknowns: fluid, and walls with neighbour rows (near water); a dry wall holds P = 0
  m_row_particle.clear();
  auto &pressure = particles.pressure();
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (!particles.solvesPressure(i)) continue;
    if (lists.hasRow(i)) m_row_particle.push_back(static_cast<std::int32_t>(i));
    else pressure[i] = 0.0;
  }
  m_local_rows = static_cast<std::int64_t>(m_row_particle.size());
  m_row_start = m_comm.exclusiveScan(m_local_rows);
  m_global_rows = m_comm.sum(m_local_rows);
  std::vector<GlobalRow> &row = particles.ppeRow();
  std::fill(row.begin(), row.end(), -1);
  for (std::int64_t r = 0; r < m_local_rows; ++r) row[m_row_particle[r]] = m_row_start + r;
  return m_global_rows;
}

void PressureSolver::assemble(const ParticleSet &particles, const NeighborList &lists) {
  throwOnPetscError(assembleMatrix(particles, lists), "PressureSolver: assembling the PPE matrix");
}

void PressureSolver::emitRows(const ParticleSet &particles, const NeighborRows &neighbors, const KernelWeight &weight,
                              double scale, LocalRows &out) const {
  // one pass over the rows: eq. (6)'s coefficient scale W(r) per pair, computed once; dummies
  // are no unknowns (their share is on the right-hand side), surface neighbours (P = 0) add to
  // the diagonal only, and pairs in the lists' skin beyond re (W = 0) are no entries. Columns
  // of this rank's unknowns go to the diagonal block (local numbers), the others to the
  // off-diagonal block (global numbers); each row part ends sorted.
  const auto &kind = particles.kind();
  const auto &surface = particles.surface();
  const auto &row_of = particles.ppeRow();
  const auto &x = particles.position();
  const double re2 = weight.re * weight.re;
  const std::int64_t row_end = m_row_start + m_local_rows;
  out.clear();
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const std::size_t i = m_row_particle[r];
    const std::size_t first = out.columns.size(), first_off = out.off_columns.size();
    double diagonal = surface[i] ? m_identity_scale : 0.0;
    double largest = 0.0, largest_to_surface = 0.0; // couplings, for the strong ones
    if (!surface[i])
      for (std::int64_t k = neighbors.begin(i); k < neighbors.end(i); ++k) {
        const std::size_t j = neighbors.index[k];
        if (kind[j] == ParticleKind::Dummy) continue;
        if (m_complete_rows && surface[j] == kDryWall) continue; // completed on the right-hand side
        const double r2 = norm2(x[j] - x[i]);
        if (r2 >= re2) continue;
        const double a = scale * weight(std::sqrt(r2));
        diagonal += a;
        largest = std::max(largest, a);
        if (surface[j]) {
          largest_to_surface = std::max(largest_to_surface, a);
          continue;
        }
        const std::int64_t column = row_of[j];
        if (column >= m_row_start && column < row_end) {
          out.columns.push_back(static_cast<PetscInt>(column - m_row_start));
          out.values.push_back(-a);
        } else {
          out.off_columns.push_back(static_cast<PetscInt>(column));
          out.off_values.push_back(-a);
        }
      }
    out.columns.push_back(static_cast<PetscInt>(r)); // the diagonal, sorted into place below
    out.values.push_back(diagonal);
    sortRow(out.columns.data() + first, out.values.data() + first, static_cast<PetscInt>(out.columns.size() - first));
    sortRow(out.off_columns.data() + first_off, out.off_values.data() + first_off,
            static_cast<PetscInt>(out.off_columns.size() - first_off));
    out.offset.push_back(static_cast<PetscInt>(out.columns.size()));
    out.off_offset.push_back(static_cast<PetscInt>(out.off_columns.size()));
    const double strong = kStrongCoupling * largest;
    out.strong.push_back(strong);
    // another rank's couplings anchor whatever their strength: that side is not seen from here
    out.anchored.push_back(surface[i] != 0 || (largest_to_surface > 0 && largest_to_surface >= strong) ||
                           out.off_columns.size() > first_off);
  }
}

std::int64_t PressureSolver::pinFloatingClusters(LocalRows &rows) const {
  const std::int64_t count = static_cast<std::int64_t>(rows.anchored.size());
  rows.pinned.assign(count, 0);
  // breadth-first from every anchored row over the local couplings that are strong for the row
  // reached (a_cr = a_rc: the weights are symmetric): what it does not reach floats
  std::vector<char> reached(rows.anchored.begin(), rows.anchored.end());
  std::vector<PetscInt> queue;
  for (std::int64_t r = 0; r < count; ++r)
    if (rows.anchored[r]) queue.push_back(static_cast<PetscInt>(r));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const PetscInt r = queue[head];
    for (PetscInt k = rows.offset[r]; k < rows.offset[r + 1]; ++k) {
      const PetscInt c = rows.columns[k];
      if (!reached[c] && -rows.values[k] >= rows.strong[c]) { // the diagonal's c = r is reached
        reached[c] = 1;
        queue.push_back(c);
      }
    }
  }
  std::int64_t floating = 0;
  for (std::int64_t r = 0; r < count; ++r) {
    if (reached[r]) continue;
    rows.pinned[r] = 1;
    ++floating;
    for (PetscInt k = rows.offset[r]; k < rows.offset[r + 1]; ++k)
      rows.values[k] = rows.columns[k] == r ? m_identity_scale : 0.0;
  }
  if (floating == 0) return 0;
  // a row reached keeps its weak couplings to a held cluster in its diagonal only (P = 0 there)
  for (std::int64_t r = 0; r < count; ++r)
    if (!rows.pinned[r])
      for (PetscInt k = rows.offset[r]; k < rows.offset[r + 1]; ++k)
        if (rows.pinned[rows.columns[k]]) rows.values[k] = 0.0;
  return floating;
}

void PressureSolver::LocalRows::clear() {
  offset.assign(1, 0);
  off_offset.assign(1, 0);
  anchored.clear();
  strong.clear();
  columns.clear();
  values.clear();
  off_columns.clear();
  off_values.clear();
}

PetscErrorCode PressureSolver::createMatrix(LocalRows &rows, Mat &matrix) {
  PetscFunctionBeginUser;
  PetscCall(MatDestroy(&matrix));
  if (m_matrix_type == MATAIJ) {
    // the rows' arrays become the matrix as they are (no copy, no insertion): they live in
    // `rows` until the next assembly, after the KSP has released this matrix
    PetscCall(MatCreateMPIAIJWithSplitArrays(m_comm.raw(), m_local_rows, m_local_rows, m_global_rows, m_global_rows,
                                             rows.offset.data(), rows.columns.data(), rows.values.data(),
                                             rows.off_offset.data(), rows.off_columns.data(), rows.off_values.data(),
                                             &matrix));
    PetscFunctionReturn(0);
  }
  // hypre's IJ format: PCHYPRE then takes the matrix as it is (no MatConvert)
  PetscCall(MatCreate(m_comm.raw(), &matrix));
  PetscCall(MatSetSizes(matrix, m_local_rows, m_local_rows, m_global_rows, m_global_rows));
  PetscCall(MatSetType(matrix, MATHYPRE));
  std::vector<PetscInt> diagonal_count(m_local_rows), off_diagonal_count(m_local_rows);
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    diagonal_count[r] = rows.offset[r + 1] - rows.offset[r];
    off_diagonal_count[r] = rows.off_offset[r + 1] - rows.off_offset[r];
  }
  PetscCall(MatHYPRESetPreallocation(matrix, 0, diagonal_count.data(), 0, off_diagonal_count.data()));
  std::vector<PetscInt> columns;
  std::vector<PetscScalar> values;
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const PetscInt row = static_cast<PetscInt>(m_row_start + r);
    columns.clear();
    values.clear();
    for (PetscInt k = rows.offset[r]; k < rows.offset[r + 1]; ++k) {
      columns.push_back(static_cast<PetscInt>(m_row_start + rows.columns[k]));
      values.push_back(rows.values[k]);
    }
    for (PetscInt k = rows.off_offset[r]; k < rows.off_offset[r + 1]; ++k) {
      columns.push_back(rows.off_columns[k]);
      values.push_back(rows.off_values[k]);
    }
    PetscCall(MatSetValues(matrix, 1, &row, static_cast<PetscInt>(columns.size()), columns.data(), values.data(),
                           INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::assembleMatrix(const ParticleSet &particles, const NeighborList &lists) {
  PetscFunctionBeginUser;
  PetscCall(PetscLogEventBegin(m_assembly_event, 0, 0, 0, 0));
  // the matrices of the last step go first: their arrays are about to be rewritten
  PetscCall(MatDestroy(&m_matrix));
  PetscCall(MatDestroy(&m_preconditioning_matrix));
  emitRows(particles, lists.wide, m_operators.laplacianWeight(), m_operators.laplacianScale(), m_wide_rows);
  m_floating_rows = pinFloatingClusters(m_wide_rows);
  PetscCall(createMatrix(m_wide_rows, m_matrix));
  if (m_amg_narrow) {
    emitRows(particles, lists.narrow(), m_narrow_laplacian.laplacianWeight(), m_narrow_laplacian.laplacianScale(),
             m_narrow_rows);
    // the preconditioner's operator has fewer couplings: it may float where the matrix does not
    pinFloatingClusters(m_narrow_rows);
    PetscCall(createMatrix(m_narrow_rows, m_preconditioning_matrix));
  }
  PetscCall(PetscLogEventEnd(m_assembly_event, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

void PressureSolver::sortRow(PetscInt *columns, PetscScalar *values, PetscInt count) {
  // insertion sort: the rows come nearly sorted (particles in cell order, neighbours found bin by
  // bin on the same cells), so this costs about one pass
  for (PetscInt k = 1; k < count; ++k) {
    const PetscInt column = columns[k];
    const PetscScalar value = values[k];
    PetscInt m = k;
    for (; m > 0 && columns[m - 1] > column; --m) {
      columns[m] = columns[m - 1];
      values[m] = values[m - 1];
    }
    columns[m] = column;
    values[m] = value;
  }
}

PressureSolveReport PressureSolver::solve(ParticleSet &particles, const NeighborList &lists,
                                          const std::vector<double> &rhs) {
  // migration changed the row distribution somewhere: every rank decides together (collective)
  const bool relayout = m_comm.any(m_vector_rows != m_local_rows);
  // the AMG hierarchy of an earlier step preconditions this step's matrix for up to
  // -ppe_setup_every solves (same rows, nearly the same couplings); 1 = set up every solve
  const bool reuse = !relayout && m_solves_since_setup > 0 && m_solves_since_setup < m_setup_every;
  m_solves_since_setup = reuse ? m_solves_since_setup + 1 : 1;
  // a new setup: the KSP lets go of the old operator and hierarchy before the new matrix is built
  if (!reuse && m_matrix) throwOnPetscError(KSPReset(m_ksp), "PressureSolver: releasing the last operator");
  assemble(particles, lists);
  PressureSolveReport report;
  throwOnPetscError(solveSystem(particles, rhs, relayout, reuse, report), "PressureSolver: solving the PPE");
  if (report.solve_error != 0)
    throw SimulationError("pressure solver failed: PETSc error " + std::to_string(report.solve_error) +
                          " in KSPSolve (the preconditioner could not be set up on this step's matrix)");
  if (!report.converged())
    throw SimulationError("pressure solve did not converge: " + report.reason_name + " after " +
                          std::to_string(report.iterations) + " iterations (residual " +
                          std::to_string(report.residual_norm) + ")");
  return report;
}

void PressureSolver::releaseFailedPreconditioner() {
  // hypre's error flag is global and sticky: after a failed setup every later hypre call,
  // destroying the failed objects included, returns it, and PETSc's next KSPReset would take
  // that for a new error (and crash in the half-destroyed objects). Clear it, release the
  // preconditioner with errors returned rather than raised, and clear what the release left.
  HYPRE_ClearAllErrors();
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  KSPReset(m_ksp);
  PetscPopErrorHandler();
  HYPRE_ClearAllErrors();
}

PetscErrorCode PressureSolver::solveSystem(ParticleSet &particles, const std::vector<double> &rhs, bool relayout,
                                           bool reuse, PressureSolveReport &report) {
  PetscScalar *b = nullptr, *p = nullptr;
  KSPConvergedReason reason;
  PetscInt iterations = 0;
  PetscReal residual = 0;
  PetscFunctionBeginUser;
  if (relayout) {
    PetscCall(VecDestroy(&m_rhs));
    PetscCall(VecDestroy(&m_solution));
    PetscCall(MatCreateVecs(m_matrix, &m_solution, &m_rhs));
    m_vector_rows = m_local_rows;
  }
  auto &pressure = particles.pressure();
  PetscCall(VecGetArray(m_rhs, &b));
  PetscCall(VecGetArray(m_solution, &p));
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const std::size_t i = m_row_particle[r];
    // a surface row is the identity scaled: its solution is the Dirichlet pressure it carries
    // a cluster without a surface (pinned) is held at P = 0 the same way
    const bool pinned = m_wide_rows.pinned[r] != 0;
    b[r] = pinned ? 0.0 : particles.surface()[i] ? m_identity_scale * pressure[i] : -rhs[i];
    p[r] = pinned ? 0.0 : pressure[i];
  }
  PetscCall(VecRestoreArray(m_rhs, &b));
  PetscCall(VecRestoreArray(m_solution, &p));

  report.floating_rows = m_floating_rows;
  PetscCall(KSPSetReusePreconditioner(m_ksp, reuse ? PETSC_TRUE : PETSC_FALSE));
  PetscCall(KSPSetOperators(m_ksp, m_matrix, m_amg_narrow ? m_preconditioning_matrix : m_matrix));
  // A matrix that the preconditioner cannot set up (hypre refuses a row of non-finite or vanishing
  // couplings when particles overlap) is a failed step, retried like a diverged solve, not a
  // fatal PETSc error: PETSc's traceback is kept off the screen and the code goes to the report.
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  const PetscErrorCode solve_error = KSPSolve(m_ksp, m_rhs, m_solution);
  PetscCall(PetscPopErrorHandler());
  report.solve_error = static_cast<int>(m_comm.max(static_cast<std::int64_t>(solve_error)));
  if (report.solve_error != 0) {
    releaseFailedPreconditioner();
    m_solves_since_setup = 0; // the next solve sets the preconditioner up anew
    PetscFunctionReturn(0);
  }
  PetscCall(KSPGetConvergedReason(m_ksp, &reason));
  PetscCall(KSPGetIterationNumber(m_ksp, &iterations));
  PetscCall(KSPGetResidualNorm(m_ksp, &residual));
  report.reason = static_cast<int>(reason);
  report.reason_name = KSPConvergedReasons[reason];
  report.iterations = static_cast<int>(iterations);
  report.residual_norm = static_cast<double>(residual);

  const PetscScalar *solution = nullptr;
  PetscCall(VecGetArrayRead(m_solution, &solution));
  for (std::int64_t r = 0; r < m_local_rows; ++r) pressure[m_row_particle[r]] = solution[r];
  PetscCall(VecRestoreArrayRead(m_solution, &solution));
  PetscFunctionReturn(0);
}

} // namespace mps
