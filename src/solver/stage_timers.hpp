#pragma once
// StageTimers: wall time per stage of the step, kept by mpslosh (for summary.json) and pushed
// as PETSc log stages, so `-log_view` breaks the run down the same way.
#include <petscsys.h>

#include <string>
#include <vector>

namespace mps {

enum class Stage { Migrate = 0, Halo, Neighbors, Predict, FreeSurface, Pressure, Correct, Probes, Output, Checkpoint, Count };

class StageTimers {
public:
  StageTimers();
  void begin(Stage stage);
  void end(Stage stage);
  double seconds(Stage stage) const { return m_seconds[static_cast<int>(stage)]; }
  static const char *name(Stage stage);
  /// Every stage's seconds, in Stage order (for a checkpoint).
  const std::vector<double> &allSeconds() const { return m_seconds; }
  /// Adds earlier seconds per stage (a restarted run continues its timers).
  void addEarlier(const std::vector<double> &seconds);

private:
  std::vector<PetscLogStage> m_log_stage;
  std::vector<double> m_seconds, m_started;
};

/// Times one stage for the lifetime of the object.
class ScopedStage {
public:
  ScopedStage(StageTimers &timers, Stage stage) : m_timers(timers), m_stage(stage) { m_timers.begin(stage); }
  ~ScopedStage() { m_timers.end(m_stage); }
  ScopedStage(const ScopedStage &) = delete;
  ScopedStage &operator=(const ScopedStage &) = delete;

private:
  StageTimers &m_timers;
  Stage m_stage;
};

} // namespace mps
