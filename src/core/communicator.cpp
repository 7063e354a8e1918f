#include "core/communicator.hpp"

namespace mps {

Communicator::Communicator(MPI_Comm comm) : m_comm(comm) {
  MPI_Comm_rank(comm, &m_rank);
  MPI_Comm_size(comm, &m_size);
}

namespace {
template <class T> T reduce(MPI_Comm comm, T v, MPI_Datatype type, MPI_Op op) {
  T out{};
  MPI_Allreduce(&v, &out, 1, type, op, comm);
  return out;
}
} // namespace

double Communicator::sum(double v) const { return reduce(m_comm, v, MPI_DOUBLE, MPI_SUM); }
double Communicator::max(double v) const { return reduce(m_comm, v, MPI_DOUBLE, MPI_MAX); }
double Communicator::min(double v) const { return reduce(m_comm, v, MPI_DOUBLE, MPI_MIN); }
std::int64_t Communicator::sum(std::int64_t v) const { return reduce(m_comm, v, MPI_INT64_T, MPI_SUM); }
std::int64_t Communicator::max(std::int64_t v) const { return reduce(m_comm, v, MPI_INT64_T, MPI_MAX); }
std::int64_t Communicator::min(std::int64_t v) const { return reduce(m_comm, v, MPI_INT64_T, MPI_MIN); }
std::uint64_t Communicator::sum(std::uint64_t v) const { return reduce(m_comm, v, MPI_UINT64_T, MPI_SUM); }

std::vector<double> Communicator::sum(const std::vector<double> &v) const {
  std::vector<double> out(v.size(), 0.0);
  MPI_Allreduce(v.data(), out.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, m_comm);
  return out;
}

std::vector<double> Communicator::max(const std::vector<double> &v) const {
  std::vector<double> out(v.size(), 0.0);
  MPI_Allreduce(v.data(), out.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, m_comm);
  return out;
}

std::int64_t Communicator::exclusiveScan(std::int64_t v) const {
  std::int64_t out = 0;
  MPI_Exscan(&v, &out, 1, MPI_INT64_T, MPI_SUM, m_comm);
  return m_rank == 0 ? 0 : out;
}

bool Communicator::any(bool v) const {
  int in = v ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, m_comm);
  return out != 0;
}

void Communicator::barrier() const { MPI_Barrier(m_comm); }

} // namespace mps
