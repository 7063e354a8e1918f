#pragma once
// ProbeRecorder: appends probe samples to OUTPUT_DIR/probes.csv, written by rank 0 and flushed
// after every row, so a run that stops early keeps its history. Columns: "time" (s), one per
// pressure probe named after it (Pa), then one per wave gauge named "gauge_<name>_m" (m above
// the tank bottom). A restarted run keeps the rows up to its restart time and appends after them.
#include "config/case_config.hpp"
#include "core/communicator.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace mps {

class ProbeRecorder {
public:
  /// \param resume_time  negative: a new file; otherwise the rows of an existing file with
  ///                     time <= resume_time are kept and the new rows follow them
  ProbeRecorder(const std::string &path, const std::vector<Probe> &probes, const std::vector<Gauge> &gauges,
                const Communicator &comm, double resume_time = -1.0);
  ~ProbeRecorder();
  ProbeRecorder(const ProbeRecorder &) = delete;
  ProbeRecorder &operator=(const ProbeRecorder &) = delete;

  /// One row: the probe pressures (Pa), then the gauge elevations (m).
  void record(double time, const std::vector<double> &pressures, const std::vector<double> &elevations);
  /// False once a row failed to reach the file (a full disk; rank 0's knowledge only: the caller
  /// reduces it at checkpoints and at the end, so a failure costs no reduction per sample).
  bool intact() const;

private:
  /// Rewrites the file with its header and the rows up to resume_time; false if it is missing.
  bool keepRowsUpTo(const std::string &path, double resume_time);

  std::FILE *m_file = nullptr; ///< open on rank 0 only
};

} // namespace mps
