#include "output/field_writer.hpp"

#include "core/error.hpp"
#include "output/hdf5_file.hpp"

#include <cstdio>
#include <filesystem>
#include <numeric>

namespace mps {

namespace {

/// Owned particles of one kind, as local indices.
std::vector<std::size_t> ownedOfKind(const ParticleSet &particles, ParticleKind kind) {
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < particles.ownedCount(); ++i)
    if (particles.kind()[i] == kind) index.push_back(i);
  return index;
}

template <class T, class Get> std::vector<T> pick(const std::vector<std::size_t> &index, Get get) {
  std::vector<T> out;
  out.reserve(index.size());
  for (std::size_t i : index) out.push_back(get(i));
  return out;
}

std::vector<double> flatten(const std::vector<Vec3> &v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3 &p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

/// 0 .. count-1 in this rank's rows of a row dataset of `count` rows in total.
std::vector<std::int64_t> connectivityRows(const Communicator &comm, std::size_t local) {
  std::vector<std::int64_t> rows(local);
  std::iota(rows.begin(), rows.end(), comm.exclusiveScan(static_cast<std::int64_t>(local)));
  return rows;
}

} // namespace

std::string outputFileName(const std::string &stem, long step) {
  char name[64];
  std::snprintf(name, sizeof name, "fields/%s_%07ld.h5", stem.c_str(), step);
  return name;
}

FieldWriter::FieldWriter(const std::string &output_dir, const FieldSelection &fields, OutputFrame frame, double n0,
                         const Communicator &comm)
    : m_dir(output_dir), m_fields(fields), m_frame(frame), m_n0(n0), m_comm(comm) {
  std::string problem;
  if (comm.isRoot()) {
    std::error_code ec;
    std::filesystem::create_directories(output_dir + "/fields", ec);
    if (ec) problem = ec.message();
  }
  if (comm.any(!problem.empty()))
    throw Error("cannot create folder '" + output_dir + "/fields'" + (problem.empty() ? "" : ": " + problem));
}

FieldOutputRecord FieldWriter::write(const ParticleSet &particles, const TankPose &pose, long step, int wall_layout) {
  if (wall_layout != m_wall_layout) {
    writeWalls(particles, step);
    m_wall_layout = wall_layout;
  }
  FieldOutputRecord record;
  record.time = pose.time;
  record.step = step;
  record.step_file = outputFileName("step", step);
  record.walls_file = m_walls_file;
  record.wall_count = m_wall_count;
  Hdf5File file(m_dir + "/" + record.step_file, Hdf5File::Mode::Create, m_comm);
  // an upper bound: every field (the earth frame's three more), 64 KiB of HDF5 metadata
  const std::uint64_t rows = static_cast<std::uint64_t>(m_fluid_count) * (4 * 3 * 8 + 8 + 8 + 1 + 4 + 8) +
                             static_cast<std::uint64_t>(m_wall_count) * (3 * 8 + 8 + 1);
  file.reserve(rows + rows / 64 + 65536);
  double local_bytes = 0.0; // this rank's rows; summed over the ranks below
  const std::vector<std::size_t> fluid = ownedOfKind(particles, ParticleKind::Fluid);
  const std::vector<std::size_t> wall = ownedOfKind(particles, ParticleKind::Wall);
  writeFluid(file, particles, fluid, local_bytes);
  writeWallState(file, particles, wall, local_bytes);
  if (m_frame == OutputFrame::Earth) writeEarthFrame(file, particles, fluid, wall, pose, local_bytes);
  record.bytes = m_comm.sum(local_bytes);
  file.createGroup("/tank");
  const Mat3 &r = pose.rotation;
  file.writeSmall("/tank/rotation", {r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)});
  file.writeSmall("/tank/translation", {pose.translation.x, pose.translation.y, pose.translation.z});
  file.writeSmall("/tank/center", {pose.center.x, pose.center.y, pose.center.z});
  file.writeSmall("/tank/euler_angles", {pose.euler_angles.x, pose.euler_angles.y, pose.euler_angles.z});
  file.writeSmall("/tank/time", std::vector<double>{pose.time});
  file.close();
  record.fluid_count = m_fluid_count;
  return record;
}

namespace {

/// Writes get(i) of the listed particles as a row dataset; returns this rank's bytes.
template <class T, class Get>
double writeColumn(Hdf5File &file, const std::string &name, const std::vector<std::size_t> &index, Get get) {
  const std::vector<T> values = pick<T>(index, get);
  file.writeRows(name, values.data(), values.size());
  return static_cast<double>(sizeof(T) * values.size());
}

/// The same for a vector per particle, written as (N, 3).
template <class Get>
double writeVectors(Hdf5File &file, const std::string &name, const std::vector<std::size_t> &index, Get get) {
  const std::vector<double> values = flatten(pick<Vec3>(index, get));
  file.writeRows(name, values.data(), index.size(), 3);
  return static_cast<double>(sizeof(double) * values.size());
}

} // namespace

void FieldWriter::writeFluid(Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &fluid,
                             double &bytes) const {
  const int rank = m_comm.rank();
  file.createGroup("/fluid");
  bytes += writeVectors(file, "/fluid/position", fluid, [&](std::size_t i) { return particles.position()[i]; });
  if (m_fields.velocity)
    bytes += writeVectors(file, "/fluid/velocity", fluid, [&](std::size_t i) { return particles.velocity()[i]; });
  if (m_fields.pressure)
    bytes += writeColumn<double>(file, "/fluid/pressure", fluid, [&](std::size_t i) { return particles.pressure()[i]; });
  if (m_fields.number_density)
    bytes += writeColumn<double>(file, "/fluid/number_density_ratio", fluid,
                                 [&](std::size_t i) { return particles.numberDensity()[i] / m_n0; });
  if (m_fields.kind)
    bytes += writeColumn<std::uint8_t>(file, "/fluid/kind", fluid,
                                       [&](std::size_t i) { return std::uint8_t(particles.surface()[i] ? 1 : 0); });
  if (m_fields.owner)
    bytes += writeColumn<std::int32_t>(file, "/fluid/owner", fluid, [&](std::size_t) { return rank; });
  if (m_fields.id)
    bytes += writeColumn<std::int64_t>(file, "/fluid/id", fluid, [&](std::size_t i) { return particles.globalId()[i]; });
}

void FieldWriter::writeWallState(Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &wall,
                                 double &bytes) const {
  file.createGroup("/wall");
  if (m_fields.pressure)
    bytes += writeColumn<double>(file, "/wall/pressure", wall, [&](std::size_t i) { return particles.pressure()[i]; });
  if (m_fields.kind)
    bytes += writeColumn<std::uint8_t>(file, "/wall/kind", wall,
                                       [&](std::size_t i) { return std::uint8_t(particles.surface()[i] ? 3 : 2); });
}

void FieldWriter::writeEarthFrame(Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &fluid,
                                  const std::vector<std::size_t> &wall, const TankPose &pose, double &bytes) const {
  const auto &x = particles.position();
  bytes += writeVectors(file, "/fluid/position_earth", fluid, [&](std::size_t i) { return pose.toEarth(x[i]); });
  if (m_fields.velocity)
    bytes += writeVectors(file, "/fluid/velocity_earth", fluid,
                          [&](std::size_t i) { return pose.rotation * particles.velocity()[i]; });
  bytes += writeVectors(file, "/wall/position_earth", wall, [&](std::size_t i) { return pose.toEarth(x[i]); });
}

void FieldWriter::writeWalls(const ParticleSet &particles, long step) {
  const std::vector<std::size_t> wall = ownedOfKind(particles, ParticleKind::Wall);
  m_walls_file = outputFileName("walls", step);
  m_wall_count = m_comm.sum(static_cast<std::int64_t>(wall.size()));
  m_fluid_count = m_comm.sum(static_cast<std::int64_t>(particles.countOwned(ParticleKind::Fluid)));
  Hdf5File file(m_dir + "/" + m_walls_file, Hdf5File::Mode::Create, m_comm);
  const std::uint64_t rows = static_cast<std::uint64_t>(m_wall_count) * (3 * 8 + 8 + 8) +
                             static_cast<std::uint64_t>(m_fluid_count) * 8;
  file.reserve(rows + rows / 64 + 65536);
  file.createGroup("/wall");
  const std::vector<double> position = flatten(pick<Vec3>(wall, [&](std::size_t i) { return particles.position()[i]; }));
  file.writeRows("/wall/position", position.data(), wall.size(), 3);
  const auto id = pick<std::int64_t>(wall, [&](std::size_t i) { return particles.globalId()[i]; });
  file.writeRows("/wall/id", id.data(), wall.size());
  const std::vector<std::int64_t> wall_rows = connectivityRows(m_comm, wall.size());
  file.writeRows("/wall/connectivity", wall_rows.data(), wall.size());
  const std::size_t fluid = particles.countOwned(ParticleKind::Fluid);
  const std::vector<std::int64_t> fluid_rows = connectivityRows(m_comm, fluid);
  file.createGroup("/fluid");
  file.writeRows("/fluid/connectivity", fluid_rows.data(), fluid);
  file.close();
}

} // namespace mps
