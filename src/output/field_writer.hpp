#pragma once
// FieldWriter: the particle fields of one output time, written collectively by all ranks into
// OUTPUT_DIR/fields/step_NNNNNNN.h5 (each rank its own rows; see Hdf5File), and the static
// wall geometry into OUTPUT_DIR/fields/walls_NNNNNNN.h5 once per wall layout.
//
// Step file:   /fluid/position (N,3), velocity (N,3), pressure, number_density_ratio,
//              kind (0 fluid, 1 fluid on the free surface), owner, id  -- as output.fields asks;
//              /wall/pressure, /wall/kind (2 wall, 3 wall marked dry/surface)  -- first wall layer;
//              /tank/rotation (3x3, tank axes to earth), translation, center, euler_angles, time;
//              in the earth frame (OutputFrame::Earth) also /fluid/position_earth (N,3) and
//              /wall/position_earth (M,3), X = c + T + R (r - c), and /fluid/velocity_earth (N,3),
//              R u: the velocity relative to the tank in the earth's axes.
// Walls file:  /wall/position (M,3), /wall/id, and the Polyvertex connectivities 0..N-1 of the
//              fluid and 0..M-1 of the walls, which ParaView needs (platform notes).
// The walls file holds the walls in the order the ranks hold them; wall particles never move,
// so that order only changes when the cells are re-partitioned: the caller then passes a new
// layout number and a new walls file is written. /fluid/position, /fluid/velocity and
// /wall/position are in the tank frame.
#include "core/communicator.hpp"
#include "core/model_choices.hpp"
#include "core/vec3.hpp"
#include "particles/particle_set.hpp"

#include <string>
#include <vector>

namespace mps {

/// Which per-particle fields an output holds besides the position (output.fields).
struct FieldSelection {
  bool velocity = true, pressure = true, number_density = true, kind = true, owner = true, id = true;
};

/// Where the tank is at an output time (earth position X = c + T + R (r - c)).
struct TankPose {
  double time = 0.0;
  Mat3 rotation;
  Vec3 translation, center, euler_angles;

  /// A tank-frame point in the earth frame.
  Vec3 toEarth(const Vec3 &r) const { return center + translation + rotation * (r - center); }
};

/// What an output wrote, for the XDMF index.
struct FieldOutputRecord {
  double time = 0.0;
  long step = 0;
  std::string step_file;  ///< relative to the output folder
  std::string walls_file; ///< relative to the output folder
  std::int64_t fluid_count = 0, wall_count = 0;
  double bytes = 0.0; ///< bytes of particle data written by all ranks
};

class FieldWriter {
public:
  FieldWriter(const std::string &output_dir, const FieldSelection &fields, OutputFrame frame, double n0,
              const Communicator &comm);

  /// Writes the owned particles' fields (collective). `wall_layout` changes when the wall
  /// particles' order on the ranks changed (a repartition or a restart).
  FieldOutputRecord write(const ParticleSet &particles, const TankPose &pose, long step, int wall_layout);

private:
  void writeWalls(const ParticleSet &particles, long step);
  /// Each writes the listed owned particles (local indices) and adds this rank's bytes to `bytes`.
  void writeFluid(class Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &fluid,
                  double &bytes) const;
  void writeWallState(class Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &wall,
                      double &bytes) const;
  void writeEarthFrame(class Hdf5File &file, const ParticleSet &particles, const std::vector<std::size_t> &fluid,
                       const std::vector<std::size_t> &wall, const TankPose &pose, double &bytes) const;

  std::string m_dir;
  FieldSelection m_fields;
  OutputFrame m_frame;
  double m_n0;
  Communicator m_comm;
  int m_wall_layout = -1;
  std::string m_walls_file;
  std::int64_t m_wall_count = 0, m_fluid_count = 0;
};

/// "fields/step_0000123.h5"-style name of an output file.
std::string outputFileName(const std::string &stem, long step);

} // namespace mps
