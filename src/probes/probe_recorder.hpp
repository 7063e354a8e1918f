#pragma once
// ProbeRecorder: appends probe samples to OUTPUT_DIR/probes.csv, written by rank 0 and flushed
// after every row, so a run that stops early keeps its history. Columns: "time" (s), one per
// pressure probe named after it (Pa), then one per wave gauge named "gauge_<name>_m" (m above
// the tank bottom).
#include "config/case_config.hpp"
#include "core/communicator.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace mps {

class ProbeRecorder {
public:
  ProbeRecorder(const std::string &path, const std::vector<Probe> &probes, const std::vector<Gauge> &gauges,
                const Communicator &comm);
  ~ProbeRecorder();
  ProbeRecorder(const ProbeRecorder &) = delete;
  ProbeRecorder &operator=(const ProbeRecorder &) = delete;

  /// One row: the probe pressures (Pa), then the gauge elevations (m).
  void record(double time, const std::vector<double> &pressures, const std::vector<double> &elevations);

private:
  std::FILE *m_file = nullptr; ///< open on rank 0 only
};

} // namespace mps
