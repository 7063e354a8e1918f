#include "ppe/pressure_solver.hpp"

#include "core/error.hpp"
#include "core/petsc_check.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <sstream>

namespace mps {

namespace {

/// BoomerAMG settings that suit 3D particle Laplacians (docs/performance.md); set only where
/// the user gave none, so every one stays overridable.
const char *const kHypreDefaults[][2] = {
    {"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"},
    {"-ppe_pc_hypre_boomeramg_interp_type", "ext+i"},
    {"-ppe_pc_hypre_boomeramg_P_max", "4"},
    {"-ppe_pc_hypre_boomeramg_agg_nl", "1"},
    {"-ppe_pc_hypre_boomeramg_strong_threshold", "0.5"},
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
      m_identity_scale(2.0 * MpsOperators::kDimension / operators.reference().lambda) {
  throwOnPetscError(createSolver(), "PressureSolver: creating the KSP");
}

PressureSolver::~PressureSolver() {
  MatDestroy(&m_matrix);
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
  PetscInt setup_every = 1;
  PetscBool set = PETSC_FALSE;
  PetscCall(PetscOptionsGetInt(nullptr, "ppe_", "-setup_every", &setup_every, &set));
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
  out.push_back({"setup_every", std::to_string(m_setup_every)});
  PetscFunctionReturn(0);
}

std::int64_t PressureSolver::numberRows(ParticleSet &particles) {
  m_row_particle.clear();
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.solvesPressure(i)) m_row_particle.push_back(static_cast<std::int32_t>(i));
  m_local_rows = static_cast<std::int64_t>(m_row_particle.size());
  m_row_start = m_comm.exclusiveScan(m_local_rows);
  m_global_rows = m_comm.sum(m_local_rows);
  std::vector<GlobalRow> &row = particles.ppeRow();
  std::fill(row.begin(), row.end(), -1);
  for (std::int64_t r = 0; r < m_local_rows; ++r) row[m_row_particle[r]] = m_row_start + r;
  return m_global_rows;
}

void PressureSolver::assemble(const ParticleSet &particles, const NeighborRows &wide) {
  throwOnPetscError(assembleMatrix(particles, wide), "PressureSolver: assembling the PPE matrix");
}

PetscErrorCode PressureSolver::assembleMatrix(const ParticleSet &particles, const NeighborRows &wide) {
  const auto &kind = particles.kind();
  const auto &surface = particles.surface();
  const auto &row_of = particles.ppeRow();
  const auto &x = particles.position();
  const std::int64_t row_end = m_row_start + m_local_rows;
  auto couples = [&](std::size_t j) { return kind[j] != ParticleKind::Dummy && !surface[j]; };
  PetscFunctionBeginUser;

  // exact preallocation: diagonal plus one entry per coupled neighbour
  std::vector<PetscInt> d_nnz(m_local_rows, 1), o_nnz(m_local_rows, 0);
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const std::size_t i = m_row_particle[r];
    if (surface[i]) continue;
    for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
      const std::size_t j = wide.index[k];
      if (!couples(j)) continue;
      (row_of[j] >= m_row_start && row_of[j] < row_end ? d_nnz[r] : o_nnz[r]) += 1;
    }
  }
  PetscCall(MatDestroy(&m_matrix));
  PetscCall(MatCreate(m_comm.raw(), &m_matrix));
  PetscCall(MatSetSizes(m_matrix, m_local_rows, m_local_rows, m_global_rows, m_global_rows));
  PetscCall(MatSetType(m_matrix, MATAIJ));
  PetscCall(MatSeqAIJSetPreallocation(m_matrix, 0, d_nnz.data()));
  PetscCall(MatMPIAIJSetPreallocation(m_matrix, 0, d_nnz.data(), 0, o_nnz.data()));
  PetscCall(MatSetOption(m_matrix, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));

  std::vector<PetscInt> cols, sorted_cols;
  std::vector<PetscScalar> vals, sorted_vals;
  std::vector<std::size_t> order;
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const std::size_t i = m_row_particle[r];
    const PetscInt row = static_cast<PetscInt>(m_row_start + r);
    cols.assign(1, row);
    vals.assign(1, 0.0);
    if (surface[i]) {
      vals[0] = m_identity_scale;
    } else {
      for (std::int64_t k = wide.begin(i); k < wide.end(i); ++k) {
        const std::size_t j = wide.index[k];
        if (kind[j] == ParticleKind::Dummy) continue;
        const double a = m_operators.laplacianCoefficient(norm(x[j] - x[i]));
        vals[0] += a;
        if (surface[j]) continue;
        cols.push_back(static_cast<PetscInt>(row_of[j]));
        vals.push_back(-a);
      }
    }
    // columns in ascending order: PETSc then appends each entry instead of shifting the row
    order.resize(cols.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cols[a] < cols[b]; });
    sorted_cols.resize(cols.size());
    sorted_vals.resize(cols.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      sorted_cols[k] = cols[order[k]];
      sorted_vals[k] = vals[order[k]];
    }
    PetscCall(MatSetValues(m_matrix, 1, &row, static_cast<PetscInt>(sorted_cols.size()), sorted_cols.data(),
                           sorted_vals.data(), INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(m_matrix, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(m_matrix, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

PressureSolveReport PressureSolver::solve(ParticleSet &particles, const NeighborRows &wide,
                                          const std::vector<double> &rhs) {
  assemble(particles, wide);
  PressureSolveReport report;
  throwOnPetscError(solveSystem(particles, rhs, report), "PressureSolver: solving the PPE");
  if (!report.converged())
    throw SimulationError("pressure solve did not converge: " + report.reason_name + " after " +
                          std::to_string(report.iterations) + " iterations (residual " +
                          std::to_string(report.residual_norm) + ")");
  return report;
}

PetscErrorCode PressureSolver::solveSystem(ParticleSet &particles, const std::vector<double> &rhs,
                                           PressureSolveReport &report) {
  PetscScalar *b = nullptr, *p = nullptr;
  KSPConvergedReason reason;
  PetscInt iterations = 0;
  PetscReal residual = 0;
  PetscFunctionBeginUser;
  PetscInt local = -1;
  if (m_rhs) PetscCall(VecGetLocalSize(m_rhs, &local));
  // migration changed the row distribution somewhere: every rank resets together (collective)
  const bool relayout = m_comm.any(local != m_local_rows);
  if (relayout) {
    if (m_rhs) PetscCall(KSPReset(m_ksp));
    PetscCall(VecDestroy(&m_rhs));
    PetscCall(VecDestroy(&m_solution));
    PetscCall(MatCreateVecs(m_matrix, &m_solution, &m_rhs));
  }
  auto &pressure = particles.pressure();
  PetscCall(VecGetArray(m_rhs, &b));
  PetscCall(VecGetArray(m_solution, &p));
  for (std::int64_t r = 0; r < m_local_rows; ++r) {
    const std::size_t i = m_row_particle[r];
    b[r] = particles.surface()[i] ? 0.0 : -rhs[i];
    p[r] = particles.surface()[i] ? 0.0 : pressure[i];
  }
  PetscCall(VecRestoreArray(m_rhs, &b));
  PetscCall(VecRestoreArray(m_solution, &p));

  // the AMG hierarchy of an earlier step preconditions this step's matrix for up to
  // -ppe_setup_every solves (same rows, nearly the same couplings); 1 = set up every solve
  const bool reuse = !relayout && m_solves_since_setup > 0 && m_solves_since_setup < m_setup_every;
  m_solves_since_setup = reuse ? m_solves_since_setup + 1 : 1;
  PetscCall(KSPSetReusePreconditioner(m_ksp, reuse ? PETSC_TRUE : PETSC_FALSE));
  PetscCall(KSPSetOperators(m_ksp, m_matrix, m_matrix));
  PetscCall(KSPSolve(m_ksp, m_rhs, m_solution));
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
