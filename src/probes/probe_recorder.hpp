#pragma once
// ProbeRecorder: appends probe samples to OUTPUT_DIR/probes.csv ("time,<name>,..." in s and Pa),
// written by rank 0 and flushed after every row, so a run that stops early keeps its history.
#include "config/case_config.hpp"
#include "core/communicator.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace mps {

class ProbeRecorder {
public:
  ProbeRecorder(const std::string &path, const std::vector<Probe> &probes, const Communicator &comm);
  ~ProbeRecorder();
  ProbeRecorder(const ProbeRecorder &) = delete;
  ProbeRecorder &operator=(const ProbeRecorder &) = delete;

  void record(double time, const std::vector<double> &pressures);

private:
  std::FILE *m_file = nullptr; ///< open on rank 0 only
};

} // namespace mps
