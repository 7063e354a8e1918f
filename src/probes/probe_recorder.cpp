#include "probes/probe_recorder.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace mps {

bool ProbeRecorder::keepRowsUpTo(const std::string &path, double resume_time) {
  std::ifstream in(path);
  std::string line, kept;
  if (!std::getline(in, line)) return false;
  kept = line + "\n";
  while (std::getline(in, line))
    if (!line.empty() && std::strtod(line.c_str(), nullptr) <= resume_time + 1e-9) kept += line + "\n";
  in.close();
  m_file = std::fopen(path.c_str(), "w");
  if (m_file) std::fputs(kept.c_str(), m_file);
  return true;
}

ProbeRecorder::ProbeRecorder(const std::string &path, const std::vector<Probe> &probes,
                             const std::vector<Gauge> &gauges, const Communicator &comm, double resume_time) {
  bool failed = false;
  if (comm.isRoot() && resume_time >= 0 && keepRowsUpTo(path, resume_time)) {
    failed = m_file == nullptr;
  } else if (comm.isRoot()) {
    m_file = std::fopen(path.c_str(), "w");
    failed = m_file == nullptr;
    if (m_file) {
      std::fprintf(m_file, "time");
      for (const Probe &p : probes) std::fprintf(m_file, ",%s", p.name.c_str());
      for (const Gauge &g : gauges) std::fprintf(m_file, ",gauge_%s_m", g.name.c_str());
      std::fprintf(m_file, "\n");
      std::fflush(m_file);
    }
  }
  if (comm.any(failed)) throw ConfigError("cannot write probe file '" + path + "'");
}

ProbeRecorder::~ProbeRecorder() {
  if (m_file) std::fclose(m_file);
}

bool ProbeRecorder::intact() const { return !m_file || !std::ferror(m_file); }

void ProbeRecorder::record(double time, const std::vector<double> &pressures, const std::vector<double> &elevations) {
  if (!m_file) return;
  std::fprintf(m_file, "%.6f", time);
  for (double p : pressures) std::fprintf(m_file, ",%.3f", p);
  for (double e : elevations) std::fprintf(m_file, ",%.6f", e);
  std::fprintf(m_file, "\n");
  std::fflush(m_file);
}

} // namespace mps
