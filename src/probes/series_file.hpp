#pragma once
// SeriesFile: a CSV time series written by rank 0 and flushed after every row, so a run that
// stops early keeps its history. The first column is "time" (s). A restarted run keeps the rows
// up to its restart time and appends after them. probes.csv and energy.csv are series files.
#include "core/communicator.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace mps {

struct SeriesColumn {
  std::string name;
  const char *format; ///< printf format of one value, e.g. "%.3f"
};

class SeriesFile {
public:
  /// \param resume_time  negative: a new file; otherwise the rows of an existing file with
  ///                     time <= resume_time are kept and the new rows follow them
  /// Throws ConfigError on every rank if rank 0 cannot write the file.
  SeriesFile(const std::string &path, std::vector<SeriesColumn> columns, const Communicator &comm,
             double resume_time = -1.0);
  ~SeriesFile();
  SeriesFile(const SeriesFile &) = delete;
  SeriesFile &operator=(const SeriesFile &) = delete;

  /// One row: time, then one value per column (rank 0 writes; other ranks do nothing).
  void record(double time, const std::vector<double> &values);
  /// False once a row failed to reach the file (rank 0's knowledge only: the caller reduces it).
  bool intact() const;

private:
  /// Rewrites the file with its header and the rows up to resume_time; false if it is missing.
  bool keepRowsUpTo(const std::string &path, double resume_time);

  std::vector<SeriesColumn> m_columns;
  std::FILE *m_file = nullptr; ///< open on rank 0 only
};

} // namespace mps
