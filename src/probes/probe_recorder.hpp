#pragma once
// ProbeRecorder: appends probe samples to OUTPUT_DIR/probes.csv (a SeriesFile: rank 0, flushed
// after every row, rows after a restart time dropped on restart). Columns: "time" (s), one per
// pressure probe named after it (Pa), then one per wave gauge named "gauge_<name>_m" (m above
// the tank bottom).
#include "config/case_config.hpp"
#include "core/communicator.hpp"
#include "probes/series_file.hpp"

#include <string>
#include <vector>

namespace mps {

class ProbeRecorder {
public:
  /// \param resume_time  negative: a new file; otherwise the rows of an existing file with
  ///                     time <= resume_time are kept and the new rows follow them
  ProbeRecorder(const std::string &path, const std::vector<Probe> &probes, const std::vector<Gauge> &gauges,
                const Communicator &comm, double resume_time = -1.0);

  /// One row: the probe pressures (Pa), then the gauge elevations (m).
  void record(double time, const std::vector<double> &pressures, const std::vector<double> &elevations);
  /// False once a row failed to reach the file (a full disk; rank 0's knowledge only: the caller
  /// reduces it at checkpoints and at the end, so a failure costs no reduction per sample).
  bool intact() const { return m_file.intact(); }

private:
  static std::vector<SeriesColumn> columns(const std::vector<Probe> &probes, const std::vector<Gauge> &gauges);

  SeriesFile m_file;
};

} // namespace mps
