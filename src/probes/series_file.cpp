#include "probes/series_file.hpp"

#include "core/error.hpp"

#include <cstdlib>
#include <fstream>

namespace mps {

bool SeriesFile::keepRowsUpTo(const std::string &path, double resume_time) {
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

SeriesFile::SeriesFile(const std::string &path, std::vector<SeriesColumn> columns, const Communicator &comm,
                       double resume_time)
    : m_columns(std::move(columns)) {
  bool failed = false;
  if (comm.isRoot() && resume_time >= 0 && keepRowsUpTo(path, resume_time)) {
    failed = m_file == nullptr;
  } else if (comm.isRoot()) {
    m_file = std::fopen(path.c_str(), "w");
    failed = m_file == nullptr;
    if (m_file) {
      std::fprintf(m_file, "time");
      for (const SeriesColumn &c : m_columns) std::fprintf(m_file, ",%s", c.name.c_str());
      std::fprintf(m_file, "\n");
      std::fflush(m_file);
    }
  }
  if (comm.any(failed)) throw ConfigError("cannot write '" + path + "'");
}

SeriesFile::~SeriesFile() {
  if (m_file) std::fclose(m_file);
}

bool SeriesFile::intact() const { return !m_file || !std::ferror(m_file); }

void SeriesFile::record(double time, const std::vector<double> &values) {
  if (!m_file) return;
  std::fprintf(m_file, "%.6f", time);
  for (std::size_t c = 0; c < values.size() && c < m_columns.size(); ++c) {
    std::fputc(',', m_file);
    std::fprintf(m_file, m_columns[c].format, values[c]);
  }
  std::fprintf(m_file, "\n");
  std::fflush(m_file);
}

} // namespace mps
