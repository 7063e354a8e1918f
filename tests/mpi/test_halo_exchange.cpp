// Halo and migration on several ranks: after a halo exchange every owned particle sees exactly
// the neighbours it has in a single-rank build of the same particle set; migration keeps the
// global count and the set of global ids, also after a repartition to any rank. Every check is
// reduced over all ranks.
#include "core/communicator.hpp"
#include "distributed_fixture.hpp"
#include "parallel/cell_decomposition.hpp"
#include "parallel/halo_plan.hpp"
#include "parallel/load_balancer.hpp"
#include "parallel/migration_plan.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

using namespace mps;
using mps::test::Distributed;

namespace {

const char *name(Partitioner p) { return p == Partitioner::Metis ? "metis" : "slabs"; }

/// Jiggles positions deterministically by global id, so the lattice is no longer regular.
void jiggle(ParticleSet &particles, double amount) {
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    const GlobalId id = particles.globalId()[i];
    particles.position()[i] += amount * Vec3{std::sin(1.3 * id), std::cos(0.7 * id), std::sin(2.9 * id + 1)};
  }
}

bool allRanks(const Communicator &comm, bool ok) { return !comm.any(!ok); }

} // namespace

TEST_CASE("every owned particle sees the same neighbours as in a single-rank build", "[halo]") {
  const Partitioner partitioner = GENERATE(Partitioner::Metis, Partitioner::Slabs);
  INFO("partitioner " << name(partitioner));
  Distributed d(partitioner);
  REQUIRE(d.comm.size() >= 2);
  jiggle(d.owned, 0.2 * d.config.spacing);
  const double wide = 4.01 * d.config.spacing, narrow = 2.1 * d.config.spacing;

  // the single-rank reference: every rank builds the whole (jiggled) set itself
  ParticleSet all = test::tankParticles(d.config);
  jiggle(all, 0.2 * d.config.spacing);
  NeighborList reference;
  buildNeighborList(all.position(), all.ownedCount(), wide, narrow, nullptr, reference);
  std::map<GlobalId, std::size_t> index_of;
  for (std::size_t i = 0; i < all.ownedCount(); ++i) index_of[all.globalId()[i]] = i;

  // as in a time step: the jiggled particles go to the owners of their cells, then the halo
  d.migrate();
  HaloPlan halo(d.decomposition, d.comm);
  halo.build(d.owned.position(), d.owned.ownedCount());
  d.owned.resizeGhosts(halo.ghostCount());
  halo.gather(d.owned.position());
  halo.gather(d.owned.globalId());
  NeighborList local;
  buildNeighborList(d.owned.position(), d.owned.ownedCount(), wide, narrow, nullptr, local);

  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i) {
    const std::size_t r = index_of.at(d.owned.globalId()[i]);
    std::set<GlobalId> mine, theirs;
    for (auto k = local.wide.begin(i); k < local.wide.end(i); ++k) mine.insert(d.owned.globalId()[local.wide.index[k]]);
    for (auto k = reference.wide.begin(r); k < reference.wide.end(r); ++k)
      theirs.insert(all.globalId()[reference.wide.index[k]]);
    mismatches += mine != theirs;
  }
  INFO("rank " << d.comm.rank() << ": " << mismatches << " owned particles with a different neighbour set");
  CHECK(allRanks(d.comm, mismatches == 0));
  CHECK(allRanks(d.comm, halo.ghostCount() > 0));
  CHECK(d.comm.sum(static_cast<std::int64_t>(d.owned.ownedCount())) == static_cast<std::int64_t>(all.ownedCount()));
}

TEST_CASE("migration keeps the particle count and the set of global ids", "[migration]") {
  const Partitioner partitioner = GENERATE(Partitioner::Metis, Partitioner::Slabs);
  INFO("partitioner " << name(partitioner));
  Distributed d(partitioner);
  const std::int64_t count = d.globalCount(), id_sum = d.idSum();
  // move every fluid particle by 1.5 l0 along x: those near a cell boundary change owner
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i)
    if (d.owned.isFluid(i)) d.owned.position()[i].x += 1.5 * d.config.spacing;
  CHECK(d.migrate() > 0);
  CHECK(d.globalCount() == count);
  CHECK(d.idSum() == id_sum);
  CHECK(allRanks(d.comm, d.ownsOnlyItsCells()));
}

TEST_CASE("a repartition after the water moved restores the balance and keeps every particle", "[balance]") {
  Distributed d(Partitioner::Metis);
  const std::int64_t count = d.globalCount(), id_sum = d.idSum();
  const double balanced = d.balancer.measureImbalance(d.ownedWork());
  INFO("imbalance after the first partition " << balanced);
  CHECK(balanced < 1.1);

  // squeeze the water into one corner (x and y halved), as if it had sloshed there; the old
  // owners take it first (it moved far: any rank), which unbalances them
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i)
    if (d.owned.isFluid(i)) {
      d.owned.position()[i].x *= 0.5;
      d.owned.position()[i].y *= 0.5;
    }
  d.migrate(MigrationPlan::Reach::AnyRank);
  const double drifted = d.balancer.measureImbalance(d.ownedWork());
  CHECK(d.balancer.isDue(drifted, 1));

  std::vector<double> work(d.decomposition.cellCount(), 0.0);
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i)
    work[d.decomposition.cellOf(d.owned.position()[i])] += particleWork(d.owned.kind()[i], true);
  d.balancer.partition(work, 1);
  d.migrate(MigrationPlan::Reach::AnyRank);
  const double rebalanced = d.balancer.measureImbalance(d.ownedWork());
  INFO("imbalance: " << drifted << " after the move, " << rebalanced << " after the repartition");
  CHECK(drifted > 1.2);
  CHECK(rebalanced < 1.1);
  CHECK(d.balancer.repartitions() == 1);
  CHECK(d.globalCount() == count);
  CHECK(d.idSum() == id_sum);
  CHECK(allRanks(d.comm, d.ownsOnlyItsCells()));
}

TEST_CASE("a tall tank's dry walls do not draw the water's work onto one rank", "[balance]") {
  // 0.6 m of tank over 0.1 m of water, partitioned as a run partitions it (METIS over the cells,
  // rank 0 giving the lattice's work): the particles with rows (fluid, walls near the water) split
  // evenly. Counted as wet (every wall 0.5, the model before 4fe91b0; ARCHITECTURE.md, "work"),
  // the dry walls take a rank's share.
  const Communicator comm{MPI_COMM_WORLD};
  CaseConfig c = mps::test::smallTank(0.01, 0.1);
  c.tank_size = {0.2, 0.1, 0.6};
  c.fluid_hi = {0.2, 0.1, 0.1};
  const TankLattice lattice(c);
  const double reach = 2.15 * c.spacing;
  const auto rowsPerRank = [&](bool dry_walls_as_wet) {
    CellDecomposition decomposition(lattice.boundsLow(), lattice.boundsHigh(), reach, comm.rank(), comm.size());
    LoadBalancer balancer(decomposition, comm, BalanceSettings{Partitioner::Metis, 1.1, 1});
    std::vector<double> work(decomposition.cellCount(), 0.0);
    if (comm.isRoot())
      lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId) {
        work[decomposition.cellOf(p)] += particleWork(kind, dry_walls_as_wet || nearBox(p, c.fluid_lo, c.fluid_hi, reach));
      });
    balancer.partition(work, 0);
    double rows = 0.0;
    lattice.forEachParticle([&](const Vec3 &p, ParticleKind kind, GlobalId) {
      const bool has_rows = kind == ParticleKind::Fluid || (kind == ParticleKind::Wall && nearBox(p, c.fluid_lo, c.fluid_hi, reach));
      if (has_rows && decomposition.ownerOf(p) == comm.rank()) rows += 1.0;
    });
    return comm.max(rows) / (comm.sum(rows) / comm.size());
  };
  const double balanced = rowsPerRank(false), dry_as_wet = rowsPerRank(true);
  INFO("rows, max over mean: " << balanced << " with dry walls light, " << dry_as_wet << " with them counted wet");
  CHECK(balanced < 1.1);
  if (comm.size() == 2) CHECK(dry_as_wet > 1.2); // the test can fail: the old weights leave a rank short
}
