#include "solver/time_step_controller.hpp"

#include <algorithm>

namespace mps {

TimeStepLimits TimeStepLimits::fromCase(const CaseConfig &config) {
  TimeStepLimits limits;
  limits.dt = config.dt;
  limits.courant = config.courant;
  limits.spacing = config.spacing;
  limits.calm_step = config.calmStep();
  limits.time_end = config.time_end;
  return limits;
}

TimeStepController::TimeStepController(const TimeStepLimits &limits) : m_limits(limits) {
  m_state.dt = largestDt();
  m_state.previous_dt = m_state.dt;
}

double TimeStepController::largestDt() const {
  if (m_limits.courant > 0) return std::min(m_limits.dt, m_limits.calm_step);
  return m_limits.dt;
}

void TimeStepController::completeStep() {
  ++m_state.step;
  m_state.time = m_state.origin_time + static_cast<double>(m_state.step - m_state.origin_step) * m_state.dt;
  m_state.previous_dt = m_state.dt;
}

void TimeStepController::chooseNext(double max_velocity) {
  double next = largestDt();
  if (m_limits.courant > 0 && max_velocity > 0)
    next = std::min(next, m_limits.courant * m_limits.spacing / max_velocity);
  next = std::min(next, kLargestRise * m_state.dt); // a slow rise: the speed that allowed it may come back
  if (m_state.step < m_state.hold_until_step) next = std::min(next, m_state.dt); // a retry's dt holds
  const double left = m_limits.time_end - m_state.time;
  // land on time.end; a step that ends there up to rounding keeps its dt (no new origin)
  if (left > 0 && left < next * (1 - 1e-9)) next = left;
  setDt(next);
}

double TimeStepController::retryFrom(const TimeStepState &start) {
  m_state = start;
  m_state.dt = 0.5 * start.dt;
  m_state.origin_time = start.time; // the halved dt counts from here
  m_state.origin_step = start.step;
  m_state.hold_until_step = start.step + kRetryHoldSteps;
  return m_state.dt;
}

void TimeStepController::restore(const TimeStepState &state) {
  m_state = state;
  if (m_state.dt > largestDt()) setDt(largestDt()); // a restart with a smaller time.dt holds from here on
}

void TimeStepController::setDt(double next) {
  if (next == m_state.dt) return;
  m_state.origin_time = m_state.time;
  m_state.origin_step = m_state.step;
  m_state.dt = next;
}

} // namespace mps
