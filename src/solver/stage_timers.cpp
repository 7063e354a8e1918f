#include "solver/stage_timers.hpp"

#include "core/petsc_check.hpp"

#include <mpi.h>

namespace mps {

namespace {
const char *const kStageNames[] = {"Migrate", "Halo", "Neighbors", "Predict", "FreeSurface", "Pressure", "Correct",
                                   "Probes", "Output", "Checkpoint"};
constexpr int kStageCount = static_cast<int>(Stage::Count);
} // namespace

const char *StageTimers::name(Stage stage) { return kStageNames[static_cast<int>(stage)]; }

StageTimers::StageTimers() : m_log_stage(kStageCount), m_seconds(kStageCount, 0.0), m_started(kStageCount, 0.0) {
  for (int s = 0; s < kStageCount; ++s)
    throwOnPetscError(PetscLogStageRegister(kStageNames[s], &m_log_stage[s]), "PetscLogStageRegister");
}

void StageTimers::begin(Stage stage) {
  const int s = static_cast<int>(stage);
  throwOnPetscError(PetscLogStagePush(m_log_stage[s]), "PetscLogStagePush");
  m_started[s] = MPI_Wtime();
}

void StageTimers::end(Stage stage) {
  const int s = static_cast<int>(stage);
  m_seconds[s] += MPI_Wtime() - m_started[s];
  throwOnPetscError(PetscLogStagePop(), "PetscLogStagePop");
}

void StageTimers::addEarlier(const std::vector<double> &seconds) {
  for (std::size_t s = 0; s < seconds.size() && s < m_seconds.size(); ++s) m_seconds[s] += seconds[s];
}

} // namespace mps
