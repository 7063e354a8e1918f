#pragma once
// TimeStepState: the step's clock as data (solver/TimeStepController owns it and changes it; a
// checkpoint keeps it whole, output/checkpoint_file.hpp), so neither copies it field by field.

namespace mps {

struct TimeStepState {
  double time = 0.0;
  long step = 0;
  double dt = 0.0;          ///< the next step's dt
  double previous_dt = 0.0; ///< the dt of the last step taken (the step that left u^n; eq. 8's source needs it)
  /// Time and step where dt took its value: t = origin time + (step - origin step) dt, so a run
  /// at a fixed dt has t = step dt exactly.
  double origin_time = 0.0;
  long origin_step = 0;
  long hold_until_step = 0; ///< dt may not rise before this step (after a retry)
};

} // namespace mps
