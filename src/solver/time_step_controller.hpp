#pragma once
// TimeStepController: the step's clock, after PETSc's TSAdapt: the time and step count, the dt
// of the next step and of the last one, its limits (time.dt, the calm limit, the Courant limit on
// the largest fluid speed), a slow rise, a failed step's halving and hold, and the last step cut
// to land on time.end. It knows no particles: TimeStepper hands it the step's largest speed.
#include "config/case_config.hpp"
#include "core/time_step_state.hpp"

namespace mps {

/// What bounds dt, from the case: time.dt, time.courant (0 = a fixed dt), l0, the calm limit
/// CaseConfig::calmStep() and time.end.
struct TimeStepLimits {
  double dt = 0.0;
  double courant = 0.0;
  double spacing = 0.0;
  double calm_step = 0.0;
  double time_end = 0.0;

  static TimeStepLimits fromCase(const CaseConfig &config);
};

class TimeStepController {
public:
  /// Steps a retried step's dt holds before it may rise again.
  static constexpr long kRetryHoldSteps = 20;
  /// The most dt may grow from one step to the next.
  static constexpr double kLargestRise = 1.25;

  explicit TimeStepController(const TimeStepLimits &limits);

  double time() const { return m_state.time; }
  long step() const { return m_state.step; }
  double dt() const { return m_state.dt; }
  double previousDt() const { return m_state.previous_dt; }
  bool finished() const { return m_state.time >= m_limits.time_end - 1e-9 * m_limits.dt; }
  const TimeStepState &state() const { return m_state; }

  /// time.dt, and with time.courant > 0 at most the calm limit: a Courant-limited run knows no
  /// speed before its first step, and the calm limit keeps a time.dt set too large from kicking
  /// the particles first.
  double largestDt() const;
  /// The step of dt() is taken: the step count, the time (from the origin) and the last dt move on.
  void completeStep();
  /// The next step's dt from the step's largest fluid speed: the Courant limit, a rise of at most
  /// kLargestRise and none while a retry's dt holds, the last step cut to end on time.end.
  void chooseNext(double max_velocity);
  /// Back to `start` (the clock at the failed step's start) with half its dt, which then holds
  /// for kRetryHoldSteps steps. Returns the new dt.
  double retryFrom(const TimeStepState &start);
  /// Continues from a checkpoint's clock; a dt above largestDt() (a restart with a smaller
  /// time.dt) is cut to it and counts from here.
  void restore(const TimeStepState &state);

private:
  /// dt takes `next` from the current time and step on (a new origin), if it differs.
  void setDt(double next);

  TimeStepLimits m_limits;
  TimeStepState m_state;
};

} // namespace mps
