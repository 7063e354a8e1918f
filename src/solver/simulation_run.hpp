#pragma once
// SimulationRun: one run of a case from t = 0 to time.end. Creates the output folder and its
// files (case_resolved.yaml, probes.csv, summary.json), drives the TimeStepper, prints a
// progress line every so many steps and writes the summary at the end.
#include "config/case_config.hpp"
#include "core/communicator.hpp"

namespace mps {

/// Runs the case; throws mps::Error (on every rank) when the run cannot go on.
void runSimulation(const CaseConfig &config, const Communicator &comm);

} // namespace mps
