// Field output and checkpoints on several ranks: what FieldWriter wrote, read back with HDF5,
// equals the particles in memory (counts, ids unique and complete, positions and pressures by
// id, owner ranks); a checkpoint read back on the same ranks gives every rank exactly its
// particles in the same order. Every check is reduced over all ranks.
#include "distributed_fixture.hpp"
#include "output/checkpoint_file.hpp"
#include "output/field_writer.hpp"
#include "output/hdf5_file.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

using namespace mps;
using mps::test::Distributed;

namespace {

bool allRanks(const Communicator &comm, bool ok) { return !comm.any(!ok); }

/// Gives every particle values that tell it apart: pressure, velocity, density and surface by id.
void markById(ParticleSet &particles, double n0) {
  for (std::size_t i = 0; i < particles.ownedCount(); ++i) {
    const double id = static_cast<double>(particles.globalId()[i]);
    particles.pressure()[i] = 1000.0 + id;
    particles.velocity()[i] = {std::sin(id), std::cos(id), 0.001 * id};
    particles.numberDensity()[i] = n0 * (0.9 + 1e-6 * id);
    particles.surface()[i] = static_cast<std::uint8_t>(particles.globalId()[i] % 3 == 0);
    particles.position()[i] += 1e-4 * Vec3{std::sin(3 * id), std::cos(5 * id), std::sin(7 * id)};
  }
}

std::string scratchFolder(const Communicator &comm, const char *name) {
  const std::string dir = std::string(name) + "_np" + std::to_string(comm.size());
  if (comm.isRoot()) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  comm.barrier(); // the folder exists before any rank goes on
  return dir;
}

} // namespace

TEST_CASE("the HDF5 fields read back equal the particles in memory", "[output]") {
  Distributed d(Partitioner::Metis);
  REQUIRE(d.comm.size() >= 2);
  const double n0 = 30.0;
  markById(d.owned, n0);
  const std::string dir = scratchFolder(d.comm, "field_output");
  FieldWriter writer(dir, FieldSelection{}, OutputFrame::Tank, n0, d.comm);
  TankPose pose;
  pose.time = 0.25;
  const FieldOutputRecord record = writer.write(d.owned, pose, 7, 0);

  std::map<GlobalId, std::size_t> mine; // owned fluid particles of this rank by id
  std::int64_t walls = 0;
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i) {
    if (d.owned.isFluid(i)) mine[d.owned.globalId()[i]] = i;
    walls += d.owned.kind()[i] == ParticleKind::Wall;
  }
  const std::int64_t fluid_total = d.comm.sum(static_cast<std::int64_t>(mine.size()));
  const std::int64_t wall_total = d.comm.sum(walls);
  CHECK(record.fluid_count == fluid_total);
  CHECK(record.wall_count == wall_total);
  CHECK(record.bytes > 0);

  Hdf5File file(dir + "/" + record.step_file, Hdf5File::Mode::Read, d.comm);
  const std::int64_t rows = file.rowCount("/fluid/id");
  std::vector<std::int64_t> id;
  std::vector<double> position, pressure, ratio;
  std::vector<std::int32_t> owner;
  file.readRows("/fluid/id", 0, rows, id);
  file.readRows("/fluid/position", 0, rows, position, 3);
  file.readRows("/fluid/pressure", 0, rows, pressure);
  file.readRows("/fluid/number_density_ratio", 0, rows, ratio);
  file.readRows("/fluid/owner", 0, rows, owner);
  CHECK(rows == fluid_total);

  // every fluid id of the lattice exactly once
  std::set<GlobalId> expected, found(id.begin(), id.end());
  d.lattice.forEachParticle([&](const Vec3 &, ParticleKind kind, GlobalId g) {
    if (kind == ParticleKind::Fluid) expected.insert(g);
  });
  CHECK(allRanks(d.comm, found.size() == id.size()));
  CHECK(allRanks(d.comm, found == expected));

  // this rank's particles, found by id, hold exactly the values in memory
  std::size_t matched = 0, wrong = 0;
  for (std::int64_t r = 0; r < rows; ++r) {
    const auto it = mine.find(id[r]);
    if (it == mine.end()) continue;
    ++matched;
    const std::size_t i = it->second;
    const Vec3 &p = d.owned.position()[i];
    const bool same = position[3 * r] == p.x && position[3 * r + 1] == p.y && position[3 * r + 2] == p.z &&
                      pressure[r] == d.owned.pressure()[i] && owner[r] == d.comm.rank() &&
                      std::abs(ratio[r] - d.owned.numberDensity()[i] / n0) < 1e-15;
    wrong += !same;
  }
  INFO("rank " << d.comm.rank() << ": " << matched << " of " << mine.size() << " found, " << wrong << " differ");
  CHECK(allRanks(d.comm, matched == mine.size() && wrong == 0));

  Hdf5File walls_file(dir + "/" + record.walls_file, Hdf5File::Mode::Read, d.comm);
  CHECK(walls_file.rowCount("/wall/position") == wall_total);
  CHECK(walls_file.rowCount("/wall/connectivity") == wall_total);
  CHECK(walls_file.rowCount("/fluid/connectivity") == fluid_total);
  CHECK(file.rowCount("/wall/pressure") == wall_total);
}

TEST_CASE("the earth frame's datasets are the tank-frame ones moved by the pose", "[output]") {
  // a pitch of 0.3 rad about y through a centre off the origin, and a translation: every fluid
  // particle's position_earth is c + T + R (r - c) and velocity_earth R u, found by id; the
  // tank-frame datasets stay as they are; the walls' earth positions have one row per wall
  Distributed d(Partitioner::Metis);
  const double n0 = 30.0;
  markById(d.owned, n0);
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i)
    d.owned.velocity()[i] = Vec3{0.1, -0.2, 0.3} + 1e-3 * static_cast<double>(d.owned.globalId()[i] % 7) * Vec3{1, 1, 1};
  const std::string dir = scratchFolder(d.comm, "field_output_earth");
  FieldWriter writer(dir, FieldSelection{}, OutputFrame::Earth, n0, d.comm);
  TankPose pose;
  pose.time = 0.5;
  const double c = std::cos(0.3), s = std::sin(0.3);
  pose.rotation.a = {c, 0, s, 0, 1, 0, -s, 0, c};
  pose.translation = {0.1, -0.2, 0.05};
  pose.center = {0.5, 0.2, 0.1};
  const FieldOutputRecord record = writer.write(d.owned, pose, 3, 0);
  Hdf5File file(dir + "/" + record.step_file, Hdf5File::Mode::Read, d.comm);
  const std::int64_t rows = file.rowCount("/fluid/id");
  std::vector<std::int64_t> id;
  std::vector<double> position, earth, velocity_earth;
  file.readRows("/fluid/id", 0, rows, id);
  file.readRows("/fluid/position", 0, rows, position, 3);
  file.readRows("/fluid/position_earth", 0, rows, earth, 3);
  file.readRows("/fluid/velocity_earth", 0, rows, velocity_earth, 3);
  std::map<GlobalId, std::size_t> mine;
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i)
    if (d.owned.isFluid(i)) mine[d.owned.globalId()[i]] = i;
  std::size_t matched = 0, wrong = 0;
  double moved = 0.0; // how far the pose moved a particle: the test would pass on an identity otherwise
  for (std::int64_t r = 0; r < rows; ++r) {
    const auto it = mine.find(id[r]);
    if (it == mine.end()) continue;
    ++matched;
    const Vec3 &x = d.owned.position()[it->second], &u = d.owned.velocity()[it->second];
    const Vec3 X = pose.center + pose.translation + pose.rotation * (x - pose.center), U = pose.rotation * u;
    const Vec3 got{earth[3 * r], earth[3 * r + 1], earth[3 * r + 2]};
    const Vec3 got_u{velocity_earth[3 * r], velocity_earth[3 * r + 1], velocity_earth[3 * r + 2]};
    const Vec3 tank{position[3 * r], position[3 * r + 1], position[3 * r + 2]};
    moved = std::max(moved, norm(got - tank));
    wrong += !(norm(got - X) < 1e-14 && norm(got_u - U) < 1e-14 && norm(tank - x) == 0.0);
  }
  INFO("rank " << d.comm.rank() << ": " << matched << " of " << mine.size() << " found, " << wrong << " differ");
  CHECK(allRanks(d.comm, matched == mine.size() && wrong == 0));
  CHECK(allRanks(d.comm, mine.empty() || moved > 0.01));
  const std::int64_t wall_total = d.comm.sum(static_cast<std::int64_t>(d.owned.countOwned(ParticleKind::Wall)));
  CHECK(file.rowCount("/wall/position_earth") == wall_total);
}

TEST_CASE("output.fields leaves out what the case does not ask for", "[output]") {
  Distributed d(Partitioner::Slabs);
  const std::string dir = scratchFolder(d.comm, "field_selection");
  FieldSelection only_pressure{false, true, false, false, false, false};
  FieldWriter writer(dir, only_pressure, OutputFrame::Tank, 30.0, d.comm);
  const FieldOutputRecord record = writer.write(d.owned, TankPose{}, 0, 0);
  Hdf5File file(dir + "/" + record.step_file, Hdf5File::Mode::Read, d.comm);
  CHECK(file.exists("/fluid/position"));
  CHECK(file.exists("/fluid/pressure"));
  CHECK(file.exists("/wall/pressure"));
  for (const char *absent : {"/fluid/velocity", "/fluid/number_density_ratio", "/fluid/kind", "/fluid/owner",
                             "/fluid/id", "/wall/kind"}) {
    INFO(absent);
    CHECK_FALSE(file.exists(absent));
  }
  // position and pressure of fluid and wall: 32 bytes per fluid particle, 8 per wall particle
  const std::int64_t fluid = d.comm.sum(static_cast<std::int64_t>(d.owned.countOwned(ParticleKind::Fluid)));
  const std::int64_t wall = d.comm.sum(static_cast<std::int64_t>(d.owned.countOwned(ParticleKind::Wall)));
  CHECK(record.bytes == Approx(32.0 * fluid + 8.0 * wall));
}

TEST_CASE("a checkpoint read on the same ranks gives every rank its particles in order", "[checkpoint]") {
  Distributed d(Partitioner::Metis);
  markById(d.owned, 30.0);
  const std::string dir = scratchFolder(d.comm, "checkpoint");
  CheckpointState state;
  state.clock.time = 1.5;
  state.clock.step = 300;
  state.partitions = 2;
  state.last_partition_step = 120;
  state.cell_owner = d.decomposition.owners();
  state.totals = {{"a", 1.0}, {"b", 2.0}, {"c", 3.0}}; // read back in name order
  state.spacing = 0.025;
  state.clock.dt = 7e-4;
  state.clock.origin_step = 250;
  state.clock.previous_dt = 8e-4;
  for (std::size_t i = 0; i < d.owned.ownedCount(); ++i) // the balance's flag, so a restart weighs as the run did
    d.owned.nearWater()[i] = d.owned.globalId()[i] % 3 == 0 ? 1 : 0;
  const std::string path = writeCheckpoint(dir, d.owned, state, d.comm);
  CHECK(resolveCheckpoint(dir) == path);

  ParticleSet back;
  const CheckpointState read = readCheckpoint(path, back, d.comm);
  CHECK(read.same_layout);
  CHECK(read.clock.step == 300);
  CHECK(read.clock.time == 1.5);
  CHECK(read.partitions == 2);
  CHECK(read.last_partition_step == 120);
  CHECK(read.totals == state.totals);
  CHECK(read.spacing == 0.025);
  CHECK(read.clock.dt == 7e-4);
  CHECK(read.clock.origin_step == 250);
  CHECK(read.clock.previous_dt == 8e-4);
  CHECK(allRanks(d.comm, read.cell_owner == state.cell_owner));
  const std::size_t n = d.owned.ownedCount();
  bool same = back.ownedCount() == n;
  for (std::size_t i = 0; same && i < n; ++i)
    same = back.globalId()[i] == d.owned.globalId()[i] && back.position()[i].x == d.owned.position()[i].x &&
           back.position()[i].y == d.owned.position()[i].y && back.position()[i].z == d.owned.position()[i].z &&
           back.velocity()[i].z == d.owned.velocity()[i].z && back.pressure()[i] == d.owned.pressure()[i] &&
           back.kind()[i] == d.owned.kind()[i] && back.nearWater()[i] == d.owned.nearWater()[i];
  CHECK(allRanks(d.comm, same));
}
