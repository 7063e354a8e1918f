// The PPE matrix assembled on several ranks (owned rows, ghost columns in the off-diagonal block)
// equals the matrix of the same particles on one rank, entry by entry, matched by global id.
// Every check is reduced over all ranks.
#include "core/communicator.hpp"
#include "distributed_fixture.hpp"
#include "mps/mps_operators.hpp"
#include "parallel/halo_plan.hpp"
#include "ppe/pressure_solver.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace mps;
using mps::test::Distributed;

namespace {

void jiggle(ParticleSet &particles, double amount) {
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    if (particles.kind()[i] != ParticleKind::Fluid) continue;
    const GlobalId id = particles.globalId()[i];
    particles.position()[i] += amount * Vec3{std::sin(1.3 * id), std::cos(0.7 * id), std::sin(2.9 * id + 1)};
  }
}

/// The same surface flags on any rank count: the top fluid layer, and walls above the water.
void markSurface(ParticleSet &particles, std::size_t count, double depth, double spacing) {
  for (std::size_t i = 0; i < count; ++i)
    particles.surface()[i] = particles.kind()[i] != ParticleKind::Dummy && particles.position()[i].z > depth - 0.6 * spacing;
}

std::vector<RowRule> rulesOf(const ParticleSet &particles) {
  std::vector<RowRule> rules;
  for (ParticleKind k : particles.kind())
    rules.push_back(k == ParticleKind::Fluid ? RowRule::Always : k == ParticleKind::Wall ? RowRule::NearAlways : RowRule::Never);
  return rules;
}

/// Row `row` of `matrix` as global id -> value, with `gid_of_row` naming the columns.
std::map<GlobalId, double> rowByGlobalId(Mat matrix, PetscInt row, const std::map<PetscInt, GlobalId> &gid_of_row) {
  std::map<GlobalId, double> entries;
  PetscInt count = 0;
  const PetscInt *columns = nullptr;
  const PetscScalar *values = nullptr;
  MatGetRow(matrix, row, &count, &columns, &values);
  for (PetscInt k = 0; k < count; ++k) entries[gid_of_row.at(columns[k])] = values[k];
  MatRestoreRow(matrix, row, &count, &columns, &values);
  return entries;
}

std::map<PetscInt, GlobalId> gidOfRow(const ParticleSet &particles) {
  std::map<PetscInt, GlobalId> gid;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.ppeRow()[i] >= 0) gid[static_cast<PetscInt>(particles.ppeRow()[i])] = particles.globalId()[i];
  return gid;
}

} // namespace

TEST_CASE("the PPE matrix on several ranks equals the single-rank matrix", "[ppe]") {
  Distributed d(Partitioner::Metis);
  REQUIRE(d.comm.size() >= 2);
  const double l0 = d.config.spacing, depth = d.config.fluid_hi.z;
  const MpsOperators ops(l0, 2.1 * l0, 4.01 * l0);
  const CellGrid grid(d.lattice.boundsLow(), d.lattice.boundsHigh(), 0.5 * 4.06 * l0);
  const double wide = 4.06 * l0, narrow = 2.15 * l0; // with a skin, as in a step

  // distributed: the jiggled particles go to their owners, then the halo, lists, rows, matrix
  jiggle(d.owned, 0.15 * l0);
  d.migrate();
  HaloPlan halo(d.decomposition, d.comm);
  halo.build(d.owned.position(), d.owned.ownedCount());
  d.owned.resizeGhosts(halo.ghostCount());
  halo.gather(d.owned.position());
  halo.gather(d.owned.kind());
  halo.gather(d.owned.globalId());
  markSurface(d.owned, d.owned.size(), depth, l0);
  NeighborList lists;
  buildNeighborList(d.owned.position(), d.owned.ownedCount(), wide, narrow, rulesOf(d.owned), grid, lists);
  PressureSolver distributed(d.comm, ops);
  distributed.numberRows(d.owned, lists);
  halo.gather(d.owned.ppeRow());
  distributed.assemble(d.owned, lists);

  // single rank: every rank builds the whole set itself
  ParticleSet all = test::tankParticles(d.config);
  jiggle(all, 0.15 * l0);
  markSurface(all, all.size(), depth, l0);
  NeighborList all_lists;
  buildNeighborList(all.position(), all.ownedCount(), wide, narrow, rulesOf(all), grid, all_lists);
  const Communicator self(PETSC_COMM_SELF);
  PressureSolver single(self, ops);
  const std::int64_t single_rows = single.numberRows(all, all_lists);
  single.assemble(all, all_lists);
  std::map<GlobalId, PetscInt> single_row_of;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.ppeRow()[i] >= 0) single_row_of[all.globalId()[i]] = static_cast<PetscInt>(all.ppeRow()[i]);

  const std::map<PetscInt, GlobalId> distributed_gid = gidOfRow(d.owned), single_gid = gidOfRow(all);
  std::set<GlobalId> owned_ids(d.owned.globalId().begin(), d.owned.globalId().begin() + d.owned.ownedCount());
  std::size_t rows = 0, mismatches = 0, off_rank_entries = 0;
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i) {
    const GlobalRow row = d.owned.ppeRow()[i];
    if (row < 0) continue;
    ++rows;
    const GlobalId id = d.owned.globalId()[i];
    const auto mine = rowByGlobalId(distributed.matrix(), static_cast<PetscInt>(row), distributed_gid);
    const auto theirs = rowByGlobalId(single.matrix(), single_row_of.at(id), single_gid);
    bool same = mine.size() == theirs.size();
    for (const auto &[gid, value] : mine) {
      const auto other = theirs.find(gid);
      same = same && other != theirs.end() && std::abs(other->second - value) <= 1e-12 * std::abs(value) + 1e-9;
    }
    mismatches += same ? 0 : 1;
    for (const auto &entry : mine) off_rank_entries += owned_ids.count(entry.first) ? 0 : 1;
  }
  INFO("rank " << d.comm.rank() << ": " << rows << " rows, " << mismatches << " differ from the single-rank rows, "
               << off_rank_entries << " entries couple to another rank");
  CHECK(!d.comm.any(mismatches != 0));
  CHECK(d.comm.sum(static_cast<std::int64_t>(rows)) == single_rows); // the same unknowns
  CHECK(d.comm.sum(static_cast<std::int64_t>(off_rank_entries)) > 0); // the off-diagonal block was exercised
}
