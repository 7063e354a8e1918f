#pragma once
// Checkpoint files: the complete state of a run at the end of a step, from which it continues
// as if it had never stopped (OUTPUT_DIR/checkpoints/checkpoint_NNNNNNN.h5).
//
//   /particles/{position, velocity, pressure, kind, id, near_water}  every owned particle, rank
//                               by rank (near_water: the load balance's flag, ParticleSet::nearWater)
//   /particles/rank_counts      owned particles per rank when written
//   /particles/checksum         sum over the rows of those six datasets of a 64-bit hash of
//                               the row's bytes and its global row index (any rank count
//                               recomputes it from its share); a mismatch on read is refused
//   /decomposition/cell_owner   the cells' owner map (reused when the rank count is the same)
//   /run/format_version         kCheckpointFormat; a file without it or with another is refused
//   /run/{time, step, partitions, last_partition_step, spacing, dt, step_dt, dt_origin_time,
//         dt_origin_step, previous_dt, dt_hold_until_step}   one named scalar each
//                               (dt_hold_until_step: 0 when a file of before it lacks it)
//   /run/totals/<name>          the run loop's running totals, one named scalar each
//
// Read back on the same number of ranks, every rank gets exactly the particles it had, in the
// same order, and the same owner map: the continued run is bitwise the run that did not stop.
// On another number of ranks each rank reads an even share and the caller partitions anew
// and migrates (MigrationPlan::Reach::AnyRank).
//
// A checkpoint is written under a temporary name and renamed when complete (every write and
// the close checked on all ranks), so a crash or a full disk while writing leaves the previous
// checkpoint as the latest one; a failed write removes its partial file.
#include "core/communicator.hpp"
#include "core/time_step_state.hpp"
#include "particles/particle_set.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mps {

/// The checkpoint layout this mpslosh writes and reads (1: the positional /run/spacing_dt of
/// before, which carried no version; 2: without /particles/near_water).
constexpr std::int64_t kCheckpointFormat = 3;

/// A named number of the run loop that a checkpoint carries without knowing what it means.
struct NamedValue {
  std::string name;
  double value = 0.0;
  bool operator==(const NamedValue &o) const { return name == o.name && value == o.value; }
};

struct CheckpointState {
  TimeStepState clock; ///< time, step and the next step's dt with its origin, previous dt and hold
  int partitions = 0;
  long last_partition_step = 0;
  std::vector<int> cell_owner;  ///< empty when the rank count differs from the writer's
  std::vector<NamedValue> totals; ///< the run loop's running totals, opaque here
  double spacing = 0.0, dt = 0.0; ///< of the case that wrote it: a restart must use the same
  int dimensions = 3;             ///< tank.dimensions of the case that wrote it (3 in files without it)
  bool same_layout = false;     ///< read on the writer's number of ranks, with its owner map
};

/// Writes the owned particles and the state (collective); returns the file's path.
std::string writeCheckpoint(const std::string &output_dir, const ParticleSet &particles, const CheckpointState &state,
                            const Communicator &comm);

/// Reads a checkpoint into `particles` (owned only, replaced) and returns its state (collective).
/// Throws ConfigError (one line naming the file) for a file that is no readable checkpoint, of
/// another format version, or whose particle data do not match its checksum.
CheckpointState readCheckpoint(const std::string &path, ParticleSet &particles, const Communicator &comm);

/// The checkpoint a -restart argument names: a file as it is; a folder: the newest checkpoint in
/// it or in its checkpoints/ subfolder. Throws ConfigError when there is none.
std::string resolveCheckpoint(const std::string &file_or_folder);

/// Deletes all but the newest `keep` checkpoints of the output folder (rank 0's work).
void pruneCheckpoints(const std::string &output_dir, int keep);

} // namespace mps
