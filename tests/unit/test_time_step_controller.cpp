// TimeStepController: the step's clock against hand-computed dt sequences.
#include "solver/time_step_controller.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {

TimeStepLimits fixedStep(double dt, double end) {
  TimeStepLimits limits;
  limits.dt = dt;
  limits.spacing = 0.01;
  limits.calm_step = 1.0;
  limits.time_end = end;
  return limits;
}

/// time.dt 5e-3, Courant 0.2 at l0 = 0.01 m, calm limit 4e-3 s, to 1 s.
TimeStepLimits courantStep() {
  TimeStepLimits limits;
  limits.dt = 5e-3;
  limits.courant = 0.2;
  limits.spacing = 0.01;
  limits.calm_step = 4e-3;
  limits.time_end = 1.0;
  return limits;
}

void takeSteps(TimeStepController &clock, int count, double max_velocity) {
  for (int k = 0; k < count; ++k) {
    clock.completeStep();
    clock.chooseNext(max_velocity);
  }
}

} // namespace

TEST_CASE("a fixed dt keeps t = step dt exactly and lands on time.end", "[time_step_controller]") {
  const double dt = 1e-3;
  TimeStepController clock(fixedStep(dt, 0.0105));
  CHECK(clock.dt() == dt);
  CHECK(clock.previousDt() == dt);
  takeSteps(clock, 10, 50.0); // no Courant limit: any speed keeps dt
  CHECK(clock.step() == 10);
  CHECK(clock.time() == 10.0 * dt);
  CHECK_FALSE(clock.finished());
  // 0.5e-3 s left: the last step is cut to it
  CHECK(clock.dt() == Approx(0.0105 - 10.0 * dt).epsilon(1e-12));
  clock.completeStep();
  CHECK(clock.time() == Approx(0.0105).epsilon(1e-14));
  CHECK(clock.finished());
}

TEST_CASE("the Courant limit, the calm limit and the slow rise", "[time_step_controller]") {
  TimeStepController clock(courantStep());
  CHECK(clock.largestDt() == 4e-3); // the calm limit under time.dt
  CHECK(clock.dt() == 4e-3);
  clock.completeStep();
  clock.chooseNext(2.0); // 0.2 * 0.01 / 2 = 1e-3
  CHECK(clock.dt() == Approx(1e-3).epsilon(1e-15));
  CHECK(clock.previousDt() == 4e-3);
  clock.completeStep();
  clock.chooseNext(0.1); // the limit is 0.02 s: the rise stops at 1.25 times
  CHECK(clock.dt() == Approx(1.25e-3).epsilon(1e-15));
  takeSteps(clock, 20, 0.1); // 1.25^n up to the calm limit, no further
  CHECK(clock.dt() == 4e-3);
  // t sums the steps: 4e-3 + 1e-3 + 1.25e-3 + ... from each origin
  CHECK(clock.time() > 0.05);
  CHECK(clock.time() < 0.1);
}

TEST_CASE("the time counts from the step where dt took its value", "[time_step_controller]") {
  TimeStepController clock(courantStep());
  takeSteps(clock, 3, 2.0); // dt 4e-3, then 1e-3 from t = 4e-3
  const TimeStepState &state = clock.state();
  CHECK(state.origin_step == 1);
  CHECK(state.origin_time == 4e-3);
  CHECK(clock.time() == 4e-3 + 2.0 * clock.dt()); // one product, not a running sum
  CHECK(clock.dt() == Approx(1e-3).epsilon(1e-15));
}

TEST_CASE("a retry halves the failed step's dt and holds it for kRetryHoldSteps steps", "[time_step_controller]") {
  TimeStepController clock(courantStep());
  takeSteps(clock, 5, 2.0);
  const TimeStepState start = clock.state(); // the clock at the failed step's start
  clock.completeStep();                      // the step that fails
  CHECK(clock.retryFrom(start) == Approx(0.5e-3).epsilon(1e-15));
  CHECK(clock.step() == start.step);
  CHECK(clock.time() == start.time);
  CHECK(clock.previousDt() == start.previous_dt);
  CHECK(clock.state().origin_step == start.step);
  CHECK(clock.state().hold_until_step == start.step + TimeStepController::kRetryHoldSteps);
  // calm flow: the dt may not rise while it holds
  for (long k = 0; k < TimeStepController::kRetryHoldSteps - 1; ++k) {
    clock.completeStep();
    clock.chooseNext(0.1);
    REQUIRE(clock.dt() == Approx(0.5e-3).epsilon(1e-15));
  }
  clock.completeStep();
  clock.chooseNext(0.1); // the hold is over
  CHECK(clock.dt() == Approx(1.25 * 0.5e-3).epsilon(1e-15));
  // a faster flow lowers it even while a retry holds
  const TimeStepState again = clock.state();
  clock.retryFrom(again);
  clock.completeStep();
  clock.chooseNext(20.0); // 0.2 * 0.01 / 20 = 1e-4
  CHECK(clock.dt() == Approx(1e-4).epsilon(1e-15));
}

TEST_CASE("a restart takes the checkpoint's clock and cuts a dt above the case's limit", "[time_step_controller]") {
  TimeStepState saved;
  saved.time = 0.25;
  saved.step = 100;
  saved.dt = 3e-3;
  saved.previous_dt = 3e-3;
  saved.origin_time = 0.1;
  saved.origin_step = 50;
  saved.hold_until_step = 0;
  TimeStepController same(courantStep());
  same.restore(saved); // 3e-3 is below the calm limit 4e-3: kept, with its origin
  CHECK(same.dt() == 3e-3);
  CHECK(same.state().origin_step == 50);
  same.completeStep();
  CHECK(same.time() == 0.1 + 51.0 * 3e-3);

  TimeStepLimits smaller = courantStep();
  smaller.dt = 2e-3; // the restart's case asks for a smaller time.dt
  TimeStepController cut(smaller);
  cut.restore(saved);
  CHECK(cut.dt() == 2e-3);
  CHECK(cut.state().origin_step == 100);
  CHECK(cut.state().origin_time == 0.25);
  CHECK(cut.previousDt() == 3e-3);
}
