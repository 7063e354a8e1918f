#pragma once
// Checkpoint files: the complete state of a run at the end of a step, from which it continues
// as if it had never stopped (OUTPUT_DIR/checkpoints/checkpoint_NNNNNNN.h5).
//
//   /particles/{position, velocity, pressure, kind, id}  every owned particle, rank by rank
//   /particles/rank_counts      owned particles per rank when written
//   /decomposition/cell_owner   the cells' owner map (reused when the rank count is the same)
//   /run/{time, step, partitions, last_partition_step, totals, spacing_dt, previous_dt}
//
// Read back on the same number of ranks, every rank gets exactly the particles it had, in the
// same order, and the same owner map: the continued run is bitwise the run that did not stop.
// On another number of ranks each rank reads an even share and the caller partitions anew
// and migrates (MigrationPlan::Reach::AnyRank).
//
// A checkpoint is written under a temporary name and renamed when complete, so a crash while
// writing leaves the previous checkpoint as the latest one.
#include "core/communicator.hpp"
#include "particles/particle_set.hpp"

#include <string>
#include <vector>

namespace mps {

struct CheckpointState {
  double time = 0.0;
  long step = 0;
  int partitions = 0;
  long last_partition_step = 0;
  std::vector<int> cell_owner;  ///< empty when the rank count differs from the writer's
  std::vector<double> totals;   ///< the run loop's running totals, opaque here
  double spacing = 0.0, dt = 0.0; ///< of the case that wrote it: a restart must use the same
  double step_dt = 0.0;           ///< the time step the next step takes (Courant limit)
  double dt_origin_time = 0.0;    ///< where step_dt took its value (time = origin + steps dt)
  long dt_origin_step = 0;
  double previous_dt = 0.0;       ///< the dt of the step that ended here (the source of eq. 8 needs it)
  bool same_layout = false;     ///< read on the writer's number of ranks, with its owner map
};

/// Writes the owned particles and the state (collective); returns the file's path.
std::string writeCheckpoint(const std::string &output_dir, const ParticleSet &particles, const CheckpointState &state,
                            const Communicator &comm);

/// Reads a checkpoint into `particles` (owned only, replaced) and returns its state (collective).
CheckpointState readCheckpoint(const std::string &path, ParticleSet &particles, const Communicator &comm);

/// The checkpoint a -restart argument names: a file as it is; a folder: the newest checkpoint in
/// it or in its checkpoints/ subfolder. Throws ConfigError when there is none.
std::string resolveCheckpoint(const std::string &file_or_folder);

/// Deletes all but the newest `keep` checkpoints of the output folder (rank 0's work).
void pruneCheckpoints(const std::string &output_dir, int keep);

} // namespace mps
