#pragma once
// A small tank's particles spread over the ranks of MPI_COMM_WORLD as a run spreads them:
// cells partitioned by LoadBalancer, each rank owning the particles in its cells.
#include "core/communicator.hpp"
#include "lattice_fixture.hpp"
#include "parallel/cell_decomposition.hpp"
#include "parallel/load_balancer.hpp"
#include "parallel/migration_plan.hpp"

namespace mps::test {

/// The small tank at the paper's Laplacian radius 4.01 l0 (a wall 5 layers deep), which the
/// tests' operators and the 4.51 l0 halo below are built for.
inline CaseConfig paperRadiusTank() {
  CaseConfig c = smallTank(0.01, 0.12);
  c.mps.re_laplacian = 4.01;
  return c;
}

struct Distributed {
  CaseConfig config = paperRadiusTank();
  Communicator comm{MPI_COMM_WORLD};
  TankLattice lattice{config};
  CellDecomposition decomposition{lattice.boundsLow(), lattice.boundsHigh(), 4.51 * config.spacing, comm.rank(),
                                  comm.size()};
  LoadBalancer balancer;
  ParticleSet owned;

  explicit Distributed(Partitioner partitioner)
      : balancer(decomposition, comm, BalanceSettings{partitioner, 1.1, 1}) {
    // rank 0 gives the work of the whole lattice, the others none: the sum is counted once
    std::vector<double> work(decomposition.cellCount(), 0.0);
    if (comm.isRoot())
      lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId) {
        work[decomposition.cellOf(p)] += particleWork(kind, true);
      });
    balancer.partition(work, 0);
    lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId id) {
      if (decomposition.ownerOf(p) == comm.rank()) owned.addOwned(p, kind, id);
    });
  }

  /// Moves the owned particles that left this rank's cells to their owners.
  std::int64_t migrate(MigrationPlan::Reach reach = MigrationPlan::Reach::Neighbors) {
    MigrationPlan migration(decomposition, comm);
    migration.build(owned.position(), owned.ownedCount(), reach);
    const std::int64_t moved = comm.sum(static_cast<std::int64_t>(migration.leavingCount()));
    owned.forEachPersistentField([&](auto &field) { migration.apply(field); });
    owned.setOwnedCount(migration.ownedAfter());
    return moved;
  }

  /// Sum of the owned particles' global ids over all ranks.
  std::int64_t idSum() const {
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < owned.ownedCount(); ++i) sum += owned.globalId()[i];
    return comm.sum(sum);
  }

  /// True on this rank when every owned particle lies in one of its cells.
  bool ownsOnlyItsCells() const {
    for (std::size_t i = 0; i < owned.ownedCount(); ++i)
      if (decomposition.ownerOf(owned.position()[i]) != comm.rank()) return false;
    return true;
  }

  std::int64_t globalCount() const { return comm.sum(static_cast<std::int64_t>(owned.ownedCount())); }

  double ownedWork() const {
    double work = 0.0;
    for (std::size_t i = 0; i < owned.ownedCount(); ++i) work += particleWork(owned.kind()[i], true);
    return work;
  }
};

} // namespace mps::test
