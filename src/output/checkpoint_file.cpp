#include "output/checkpoint_file.hpp"

#include "core/error.hpp"
#include "output/hdf5_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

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

} // namespace

std::string writeCheckpoint(const std::string &output_dir, const ParticleSet &particles, const CheckpointState &state,
                            const Communicator &comm) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%07ld.h5", state.step);
  const std::string folder = output_dir + "/checkpoints", path = folder + "/" + name, partial = path + ".partial";
  if (comm.isRoot()) fs::create_directories(folder);
  comm.barrier(); // the folder exists before any rank opens the file
  const std::size_t n = particles.ownedCount();
  {
    Hdf5File file(partial, Hdf5File::Mode::Create, comm);
    file.createGroup("/particles");
    file.writeRows("/particles/position", flatten(particles.position(), n).data(), n, 3);
    file.writeRows("/particles/velocity", flatten(particles.velocity(), n).data(), n, 3);
    file.writeRows("/particles/pressure", particles.pressure().data(), n);
    std::vector<std::uint8_t> kind(n);
    for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::uint8_t>(particles.kind()[i]);
    file.writeRows("/particles/kind", kind.data(), n);
    file.writeRows("/particles/id", particles.globalId().data(), n);
    const std::vector<std::int32_t> count{static_cast<std::int32_t>(n)};
    file.writeRows("/particles/rank_counts", count.data(), 1);
    file.createGroup("/decomposition");
    file.writeSmallIntegers("/decomposition/cell_owner", std::vector<std::int64_t>(state.cell_owner.begin(), state.cell_owner.end()));
    file.createGroup("/run");
    file.writeSmall("/run/time", std::vector<double>{state.time});
    file.writeSmallIntegers("/run/step", {state.step, state.partitions, state.last_partition_step});
    file.writeSmall("/run/totals", state.totals);
    file.writeSmall("/run/spacing_dt", std::vector<double>{state.spacing, state.dt, state.step_dt, state.dt_origin_time,
                                                           static_cast<double>(state.dt_origin_step)});
    file.writeSmall("/run/previous_dt", std::vector<double>{state.previous_dt});
  }
  std::string problem;
  if (comm.isRoot() && std::rename(partial.c_str(), path.c_str()) != 0) problem = "cannot rename " + partial;
  if (comm.any(!problem.empty())) throw Error("checkpoint: " + problem);
  return path;
}

CheckpointState readCheckpoint(const std::string &path, ParticleSet &particles, const Communicator &comm) {
  Hdf5File file(path, Hdf5File::Mode::Read, comm);
  CheckpointState state;
  state.time = file.readSmallReal("/run/time").at(0);
  const std::vector<std::int64_t> step = file.readSmallInteger("/run/step");
  state.step = step.at(0);
  state.partitions = static_cast<int>(step.at(1));
  state.last_partition_step = step.at(2);
  state.totals = file.readSmallReal("/run/totals");
  const std::vector<double> spacing_dt = file.readSmallReal("/run/spacing_dt");
  if (spacing_dt.size() != 5) // before the Courant limit it held spacing and dt only
    throw ConfigError("-restart: " + path + " was written by an older mpslosh (no time-step state); start the run afresh");
  state.spacing = spacing_dt.at(0);
  state.dt = spacing_dt.at(1);
  state.step_dt = spacing_dt.at(2);
  state.dt_origin_time = spacing_dt.at(3);
  state.dt_origin_step = static_cast<long>(spacing_dt.at(4));
  if (!file.exists("/run/previous_dt")) // before the dt-consistent source (and 5 wall layers)
    throw ConfigError("-restart: " + path + " was written by an older mpslosh (no previous time step, fewer wall "
                      "layers); start the run afresh");
  state.previous_dt = file.readSmallReal("/run/previous_dt").at(0);
  const std::int64_t writers = file.rowCount("/particles/rank_counts"), total = file.rowCount("/particles/id");
  std::vector<std::int32_t> counts32;
  file.readRows("/particles/rank_counts", 0, static_cast<std::size_t>(writers), counts32);
  const std::vector<std::int64_t> counts(counts32.begin(), counts32.end());
  state.same_layout = writers == comm.size();
  if (state.same_layout) {
    const std::vector<std::int64_t> owner = file.readSmallInteger("/decomposition/cell_owner");
    state.cell_owner.assign(owner.begin(), owner.end());
  }
  const auto [first, count] = readShare(counts, total, comm);
  const std::size_t n = static_cast<std::size_t>(count);
  std::vector<double> position, velocity, pressure;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> id;
  file.readRows("/particles/position", first, n, position, 3);
  file.readRows("/particles/velocity", first, n, velocity, 3);
  file.readRows("/particles/pressure", first, n, pressure);
  file.readRows("/particles/kind", first, n, kind);
  file.readRows("/particles/id", first, n, id);
  particles = ParticleSet();
  for (std::size_t i = 0; i < n; ++i) {
    particles.addOwned({position[3 * i], position[3 * i + 1], position[3 * i + 2]}, static_cast<ParticleKind>(kind[i]),
                       id[i]);
    particles.velocity()[i] = {velocity[3 * i], velocity[3 * i + 1], velocity[3 * i + 2]};
    particles.pressure()[i] = pressure[i];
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
