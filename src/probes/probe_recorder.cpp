#include "probes/probe_recorder.hpp"

namespace mps {

std::vector<SeriesColumn> ProbeRecorder::columns(const std::vector<Probe> &probes, const std::vector<Gauge> &gauges) {
  std::vector<SeriesColumn> out;
  for (const Probe &p : probes) out.push_back({p.name, "%.3f"});
  for (const Gauge &g : gauges) out.push_back({"gauge_" + g.name + "_m", "%.6f"});
  return out;
}

ProbeRecorder::ProbeRecorder(const std::string &path, const std::vector<Probe> &probes,
                             const std::vector<Gauge> &gauges, const Communicator &comm, double resume_time)
    : m_file(path, columns(probes, gauges), comm, resume_time) {}

void ProbeRecorder::record(double time, const std::vector<double> &pressures, const std::vector<double> &elevations) {
  std::vector<double> row(pressures);
  row.insert(row.end(), elevations.begin(), elevations.end());
  m_file.record(time, row);
}

} // namespace mps
