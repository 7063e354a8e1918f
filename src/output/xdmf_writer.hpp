#pragma once
// XdmfWriter: OUTPUT_DIR/fields.xmf, the XDMF 3 descriptor that ParaView and VisIt open as one
// time series. A temporal collection holds one spatial collection per output time with three
// grids: "fluid" and "wall" (Polyvertex with an explicit connectivity, datasets by HDF5 paths
// relative to the .xmf) and "tank" (the tank box as one hexahedron; in a 2D run the tank's
// rectangle in the particles' x-z plane, y = width / 2, as one quadrilateral). The tank pose of each
// output is in the step file (/tank/...) and in an Information element of its grid. In the earth
// frame (OutputFrame::Earth) the grids read the step file's position_earth and velocity_earth
// and the tank's corners are moved by the output's pose; in the tank frame they read the
// tank-frame datasets and the tank stands at the origin.
//
// Rank 0 only (a failure throws on rank 0 only: the caller makes it collective). After every output the whole descriptor is written to a temporary file and
// renamed over fields.xmf, so a reader always sees a complete file that ends at the last
// complete output, also when the run is cut off. OUTPUT_DIR/fields_index.csv lists the same
// outputs, one line each, so that a restarted run picks the list up (restore()).
#include "output/field_writer.hpp"

#include <string>
#include <vector>

namespace mps {

class XdmfWriter {
public:
  /// \param dimensions 3, or 2: the tank drawn as the rectangle of the x-z plane
  XdmfWriter(const std::string &output_dir, const FieldSelection &fields, const Vec3 &tank_size, int dimensions = 3,
             OutputFrame frame = OutputFrame::Tank);

  /// Adds an output and rewrites fields.xmf; appends it to fields_index.csv.
  void add(const FieldOutputRecord &record, const TankPose &pose);
  /// Reads fields_index.csv of an earlier run into this folder and keeps the outputs up to
  /// and including `last_step` (a restart continues from there).
  void restore(long last_step);
  std::size_t outputCount() const { return m_records.size(); }

private:
  struct Entry {
    FieldOutputRecord record;
    TankPose pose;
  };
  void writeDescriptor() const;
  void writeIndex() const;
  std::string grids(const Entry &entry) const;
  std::string tankGrid(const TankPose &pose) const;

  std::string m_dir;
  FieldSelection m_fields;
  Vec3 m_tank_size;
  int m_dimensions;
  OutputFrame m_frame;
  std::vector<Entry> m_records;
};

} // namespace mps
