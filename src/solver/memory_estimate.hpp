#pragma once
// The memory a case needs, judged at start-up before any particle is made: the lattice counts
// its particles (TankLattice::count) and a figure per particle measured on this code gives the
// resident memory per rank, which is compared with what the node has available per rank.
// Called once, collectively, by runSimulation before the output folder is touched.
#include "config/case_config.hpp"
#include "core/communicator.hpp"

#include <cstdint>

namespace mps {

struct MemoryEstimate {
  std::int64_t particles = 0;    ///< fluid, wall and dummy, all ranks
  double needed_mb = 0.0;        ///< resident memory per rank (MB) at this rank count
  double available_mb = 0.0;     ///< available per rank on the tightest node (MB)
  int ranks_that_fit = 0;        ///< the fewest ranks at this many per node that fit; 0: none
};

/// The estimate for `config` on `comm`'s ranks (collective).
MemoryEstimate estimateMemory(const CaseConfig &config, const Communicator &comm);

/// Throws ConfigError on every rank, with the estimate and the rank count that would fit, when
/// the case needs more memory per rank than the node has available.
void refuseIfTooLarge(const CaseConfig &config, const Communicator &comm);

} // namespace mps
