#include "solver/memory_estimate.hpp"

#include "core/error.hpp"
#include "motion/tank_lattice.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace mps {

namespace {

// Resident memory per rank = kFixedMb + kBytesPerParticle x (all particles / ranks): a line
// through two runs of cases/hydrostatic at commit 196c46b + this branch, 2 ranks, -time_end
// 0.003, on the 2-core Debian 12 machine (summary.json's peak_rss_mb_max_rank):
//   -particles_spacing 0.05:   8 280 particles,  50.6 MB
//   l0 = 0.0125 (the case):  104 760 particles, 261.9 MB   ->  4 380 bytes a particle, 32.5 MB fixed.
// hydrostatic_coarse (l0 = 0.025 m, 25 760 particles, 72.5 MB) lies under the line, a deeper fill of it
// (fluid.depth 0.45 m, 29 344 particles, 96.4 MB) on it: fluid costs more than wall and dummy
// particles (their neighbour lists and PPE rows), so a case of mostly fluid may need more.
constexpr double kBytesPerParticle = 4380.0;
constexpr double kFixedMb = 32.5;

/// Bytes the system can give this node's processes: MemAvailable, or less under a cgroup limit.
double availableBytes() {
  double available = -1.0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kb = 0.0;
  std::string unit;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") available = kb * 1024.0;
  std::ifstream limit("/sys/fs/cgroup/memory.max"), current("/sys/fs/cgroup/memory.current");
  double max_bytes = 0.0, used = 0.0;
  if (limit >> max_bytes && current >> used && max_bytes > used)
    available = available < 0 ? max_bytes - used : std::min(available, max_bytes - used);
  return available;
}

/// Ranks of `comm` on this rank's node.
int ranksOnThisNode(const Communicator &comm) {
  MPI_Comm node;
  MPI_Comm_split_type(comm.raw(), MPI_COMM_TYPE_SHARED, comm.rank(), MPI_INFO_NULL, &node);
  int size = 1;
  MPI_Comm_size(node, &size);
  MPI_Comm_free(&node);
  return size;
}

} // namespace

MemoryEstimate estimateMemory(const CaseConfig &config, const Communicator &comm) {
  MemoryEstimate e;
  e.particles = TankLattice(config).count().total();
  const double per_rank_particles = static_cast<double>(e.particles) / comm.size();
  e.needed_mb = kFixedMb + kBytesPerParticle * per_rank_particles / 1e6;
  const double available = availableBytes();
  e.available_mb = comm.min(available < 0 ? 1e30 : available / 1e6 / ranksOnThisNode(comm));
  const double room = e.available_mb - kFixedMb; // for particles, per rank
  e.ranks_that_fit = room <= 0 ? 0
                               : static_cast<int>(std::ceil(kBytesPerParticle * static_cast<double>(e.particles) /
                                                            1e6 / room));
  return e;
}

void refuseIfTooLarge(const CaseConfig &config, const Communicator &comm) {
  const MemoryEstimate e = estimateMemory(config, comm);
  if (e.needed_mb <= e.available_mb) return;
  char message[512];
  std::snprintf(message, sizeof message,
                "the case will not fit in memory: %lld particles (particles.spacing = %g m) need about %.0f MB per "
                "rank on %d ranks (%.0f bytes a particle + %.0f MB), %.0f MB are available per rank; %s",
                static_cast<long long>(e.particles), config.spacing, e.needed_mb, comm.size(), kBytesPerParticle,
                kFixedMb, e.available_mb,
                e.ranks_that_fit > 0 ? ("it would fit on " + std::to_string(e.ranks_that_fit) +
                                        " ranks at this many ranks per node, or give a larger particles.spacing")
                                           .c_str()
                                     : "give a larger particles.spacing");
  throw ConfigError(message);
}

} // namespace mps
