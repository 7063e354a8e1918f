#include "output/checkpoint_file.hpp"

#include "core/error.hpp"
#include "output/hdf5_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace fs = std::filesystem;

namespace mps {

namespace {

std::vector<double> flatten(const std::vector<Vec3> &v, std::size_t n) {
  std::vector<double> out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    out[3 * i] = v[i].x;
    out[3 * i + 1] = v[i].y;
    out[3 * i + 2] = v[i].z;
  }
  return out;
}

/// Checkpoints of a folder, oldest first (the step number in the name orders them).
std::vector<fs::path> checkpointsIn(const fs::path &folder) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const auto &entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("checkpoint_", 0) == 0 && entry.path().extension() == ".h5") found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// This rank's first row and row count when reading `total` rows written as `counts` per rank.
std::pair<std::int64_t, std::int64_t> readShare(const std::vector<std::int64_t> &counts, std::int64_t total,
                                                const Communicator &comm) {
  if (static_cast<int>(counts.size()) == comm.size()) {
    std::int64_t first = 0;
    for (int r = 0; r < comm.rank(); ++r) first += counts[r];
    return {first, counts[comm.rank()]};
  }
  const std::int64_t first = total * comm.rank() / comm.size(), next = total * (comm.rank() + 1) / comm.size();
  return {first, next - first};
}

/// 64-bit FNV-1a hash of one row's bytes, seeded by the dataset and the row's global index.
std::uint64_t rowHash(std::uint64_t dataset, std::int64_t row, const unsigned char *bytes, std::size_t n) {
  std::uint64_t h = 14695981039346656037ull ^ (dataset * 0x9E3779B97F4A7C15ull) ^ static_cast<std::uint64_t>(row);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ bytes[k]) * 1099511628211ull;
  return h;
}

/// Sum (mod 2^64) of the row hashes of rows [first, first + rows) of one dataset on this rank.
template <class T>
std::uint64_t datasetSum(std::uint64_t dataset, std::int64_t first, const std::vector<T> &values, std::size_t rows) {
  const std::size_t row_bytes = rows > 0 ? values.size() / rows * sizeof(T) : 0;
  const auto *bytes = reinterpret_cast<const unsigned char *>(values.data());
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < rows; ++i) sum += rowHash(dataset, first + static_cast<std::int64_t>(i), bytes + i * row_bytes, row_bytes);
  return sum;
}

/// The particle rows a checkpoint holds, as written and read.
struct ParticleRows {
  std::vector<double> position, velocity, pressure; ///< position and velocity flattened (x, y, z)
  std::vector<std::uint8_t> kind, near_water;
  std::vector<std::int64_t> id;

  /// This rank's share of the checksum: its rows start at global row `first`.
  std::uint64_t checksum(std::int64_t first) const {
    const std::size_t n = id.size();
    return datasetSum(1, first, position, n) + datasetSum(2, first, velocity, n) + datasetSum(3, first, pressure, n) +
           datasetSum(4, first, kind, n) + datasetSum(5, first, id, n) + datasetSum(6, first, near_water, n);
  }
};

ParticleRows rowsOf(const ParticleSet &particles) {
  const std::size_t n = particles.ownedCount();
  ParticleRows rows;
  rows.position = flatten(particles.position(), n);
  rows.velocity = flatten(particles.velocity(), n);
  rows.pressure.assign(particles.pressure().begin(), particles.pressure().begin() + static_cast<std::ptrdiff_t>(n));
  rows.kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) rows.kind[i] = static_cast<std::uint8_t>(particles.kind()[i]);
  rows.id.assign(particles.globalId().begin(), particles.globalId().begin() + static_cast<std::ptrdiff_t>(n));
  rows.near_water.assign(particles.nearWater().begin(), particles.nearWater().begin() + static_cast<std::ptrdiff_t>(n));
  return rows;
}

void writeContents(Hdf5File &file, const ParticleRows &rows, const CheckpointState &state, const Communicator &comm) {
  const std::size_t n = rows.id.size();
  file.createGroup("/particles");
  file.writeRows("/particles/position", rows.position.data(), n, 3);
  file.writeRows("/particles/velocity", rows.velocity.data(), n, 3);
  file.writeRows("/particles/pressure", rows.pressure.data(), n);
  file.writeRows("/particles/kind", rows.kind.data(), n);
  file.writeRows("/particles/id", rows.id.data(), n);
  file.writeRows("/particles/near_water", rows.near_water.data(), n);
  const std::vector<std::int32_t> count{static_cast<std::int32_t>(n)};
  file.writeRows("/particles/rank_counts", count.data(), 1);
  const std::uint64_t checksum = comm.sum(rows.checksum(comm.exclusiveScan(static_cast<std::int64_t>(n))));
  file.writeSmallIntegers("/particles/checksum", {static_cast<std::int64_t>(checksum)});
  file.createGroup("/decomposition");
  file.writeSmallIntegers("/decomposition/cell_owner",
                          std::vector<std::int64_t>(state.cell_owner.begin(), state.cell_owner.end()));
  file.createGroup("/run/totals");
  file.writeSmallIntegers("/run/format_version", {kCheckpointFormat});
  const auto real = [&](const char *name, double v) { file.writeSmall(std::string("/run/") + name, {v}); };
  const auto integer = [&](const char *name, std::int64_t v) { file.writeSmallIntegers(std::string("/run/") + name, {v}); };
  real("time", state.clock.time);
  integer("step", state.clock.step);
  integer("partitions", state.partitions);
  integer("last_partition_step", state.last_partition_step);
  real("spacing", state.spacing);
  integer("dimensions", state.dimensions);
  real("dt", state.dt);
  real("step_dt", state.clock.dt);
  real("dt_origin_time", state.clock.origin_time);
  integer("dt_origin_step", state.clock.origin_step);
  real("previous_dt", state.clock.previous_dt);
  integer("dt_hold_until_step", state.clock.hold_until_step);
  for (const NamedValue &total : state.totals) file.writeSmall("/run/totals/" + total.name, {total.value});
}

/// An upper bound of a checkpoint file's size: 65 bytes a particle, the owner map, 64 KiB of
/// HDF5 metadata (measured: 2104 bytes before the first dataset, 1.7 MB for 26 000 particles).
std::uint64_t checkpointBytes(std::int64_t particles, const CheckpointState &state, const Communicator &comm) {
  const std::uint64_t data = static_cast<std::uint64_t>(particles) * (3 * 8 + 3 * 8 + 8 + 1 + 8) +
                             4 * static_cast<std::uint64_t>(comm.size()) + 8 * state.cell_owner.size() +
                             8 * state.totals.size();
  return data + data / 64 + 65536;
}

/// Refuses a file that is no checkpoint of this format (one line naming the file and versions).
void checkFormat(const Hdf5File &file, const std::string &path) {
  if (!file.exists("/run/format_version")) {
    if (file.exists("/run/spacing_dt") || file.exists("/run/time"))
      throw ConfigError("-restart: " + path + " is a checkpoint of an older mpslosh (format version 1, no "
                        "/run/format_version); this mpslosh reads format version " + std::to_string(kCheckpointFormat) +
                        ": start the run afresh");
    throw ConfigError("-restart: " + path + " is no mpslosh checkpoint (no /run/format_version)");
  }
  const std::vector<std::int64_t> version = file.readSmallInteger("/run/format_version");
  if (version.size() != 1 || version[0] != kCheckpointFormat)
    throw ConfigError("-restart: " + path + " is checkpoint format version " +
                      (version.empty() ? std::string("?") : std::to_string(version[0])) +
                      "; this mpslosh reads format version " + std::to_string(kCheckpointFormat) + " only");
}

CheckpointState readState(const Hdf5File &file) {
  CheckpointState state;
  const auto real = [&](const char *name) { return file.readSmallReal(std::string("/run/") + name).at(0); };
  const auto integer = [&](const char *name) { return file.readSmallInteger(std::string("/run/") + name).at(0); };
  state.clock.time = real("time");
  state.clock.step = static_cast<long>(integer("step"));
  state.partitions = static_cast<int>(integer("partitions"));
  state.last_partition_step = static_cast<long>(integer("last_partition_step"));
  state.spacing = real("spacing");
  if (file.exists("/run/dimensions")) state.dimensions = static_cast<int>(integer("dimensions"));
  state.dt = real("dt");
  state.clock.dt = real("step_dt");
  state.clock.origin_time = real("dt_origin_time");
  state.clock.origin_step = static_cast<long>(integer("dt_origin_step"));
  state.clock.previous_dt = real("previous_dt");
  if (file.exists("/run/dt_hold_until_step"))
    state.clock.hold_until_step = static_cast<long>(integer("dt_hold_until_step"));
  for (const std::string &name : file.members("/run/totals"))
    state.totals.push_back({name, file.readSmallReal("/run/totals/" + name).at(0)});
  return state;
}

} // namespace

std::string writeCheckpoint(const std::string &output_dir, const ParticleSet &particles, const CheckpointState &state,
                            const Communicator &comm) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%07ld.h5", state.clock.step);
  const std::string folder = output_dir + "/checkpoints", path = folder + "/" + name, partial = path + ".partial";
  std::error_code ec;
  if (comm.isRoot()) fs::create_directories(folder, ec);
  if (comm.any(static_cast<bool>(ec))) throw Error("checkpoint: cannot create folder " + folder + ": " + ec.message());
  try {
    Hdf5File file(partial, Hdf5File::Mode::Create, comm);
    file.reserve(checkpointBytes(comm.sum(static_cast<std::int64_t>(particles.ownedCount())), state, comm));
    writeContents(file, rowsOf(particles), state, comm);
    file.close();
  } catch (const Error &e) {
    if (comm.isRoot()) fs::remove(partial, ec);
    const std::vector<fs::path> kept = checkpointsIn(folder);
    throw Error("checkpoint at step " + std::to_string(state.clock.step) + " not written: " + e.what() + "; " +
                (kept.empty() ? std::string("there is no earlier checkpoint")
                              : "the newest complete checkpoint stays " + kept.back().string()));
  }
  std::string problem;
  if (comm.isRoot() && std::rename(partial.c_str(), path.c_str()) != 0) problem = "cannot rename " + partial;
  if (comm.any(!problem.empty())) throw Error("checkpoint: " + problem);
  return path;
}

CheckpointState readCheckpoint(const std::string &path, ParticleSet &particles, const Communicator &comm) {
  const std::string unreadable = "-restart: " + path + " is not a readable mpslosh checkpoint (truncated or corrupt?)";
  std::unique_ptr<Hdf5File> file;
  try {
    file = std::make_unique<Hdf5File>(path, Hdf5File::Mode::Read, comm);
  } catch (const Error &) {
    throw ConfigError(unreadable);
  }
  checkFormat(*file, path);
  CheckpointState state;
  ParticleRows rows;
  std::int64_t first = 0;
  std::uint64_t stored = 0;
  try {
    state = readState(*file);
    const std::int64_t writers = file->rowCount("/particles/rank_counts"), total = file->rowCount("/particles/id");
    std::vector<std::int32_t> counts32;
    file->readRows("/particles/rank_counts", 0, static_cast<std::size_t>(writers), counts32);
    const std::vector<std::int64_t> counts(counts32.begin(), counts32.end());
    state.same_layout = writers == comm.size();
    if (state.same_layout) {
      const std::vector<std::int64_t> owner = file->readSmallInteger("/decomposition/cell_owner");
      state.cell_owner.assign(owner.begin(), owner.end());
    }
    const auto share = readShare(counts, total, comm);
    first = share.first;
    const std::size_t n = static_cast<std::size_t>(share.second);
    file->readRows("/particles/position", first, n, rows.position, 3);
    file->readRows("/particles/velocity", first, n, rows.velocity, 3);
    file->readRows("/particles/pressure", first, n, rows.pressure);
    file->readRows("/particles/kind", first, n, rows.kind);
    file->readRows("/particles/id", first, n, rows.id);
    file->readRows("/particles/near_water", first, n, rows.near_water);
    stored = static_cast<std::uint64_t>(file->readSmallInteger("/particles/checksum").at(0));
  } catch (const std::exception &e) { // an Error of Hdf5File, or at() of a dataset left empty
    throw ConfigError(unreadable + ": " + e.what());
  }
  if (comm.sum(rows.checksum(first)) != stored)
    throw ConfigError("-restart: " + path + ": the particle data do not match the checkpoint's checksum (corrupt "
                      "file?); restart from an earlier checkpoint");
  particles = ParticleSet();
  const std::size_t n = rows.id.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double *r = &rows.position[3 * i], *u = &rows.velocity[3 * i];
    particles.addOwned({r[0], r[1], r[2]}, static_cast<ParticleKind>(rows.kind[i]), rows.id[i]);
    particles.velocity()[i] = {u[0], u[1], u[2]};
    particles.pressure()[i] = rows.pressure[i];
    particles.nearWater()[i] = rows.near_water[i];
  }
  return state;
}

std::string resolveCheckpoint(const std::string &file_or_folder) {
  const fs::path given(file_or_folder);
  std::error_code ec;
  if (fs::is_regular_file(given, ec)) return given.string();
  if (!fs::is_directory(given, ec)) throw ConfigError("-restart: no such file or folder '" + file_or_folder + "'");
  std::vector<fs::path> found = checkpointsIn(given);
  if (found.empty()) found = checkpointsIn(given / "checkpoints");
  if (found.empty()) throw ConfigError("-restart: no checkpoint_*.h5 in '" + file_or_folder + "' or its checkpoints/");
  return found.back().string();
}

void pruneCheckpoints(const std::string &output_dir, int keep) {
  std::vector<fs::path> found = checkpointsIn(fs::path(output_dir) / "checkpoints");
  std::error_code ec;
  for (std::size_t k = 0; k + keep < found.size(); ++k) fs::remove(found[k], ec);
}

} // namespace mps
