#include "output/xdmf_writer.hpp"

#include "core/error.hpp"

#include <cstdio>
#include <algorithm>
#include <fstream>
#include <sstream>

namespace mps {

namespace {

std::string dataItem(const std::string &file, const std::string &dataset, std::int64_t rows, int columns,
                     const char *number_type, int precision) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << rows;
  if (columns > 1) s << " " << columns;
  s << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":"
    << dataset << "</DataItem>";
  return s.str();
}

std::string attribute(const std::string &name, bool vector, const std::string &item) {
  return "<Attribute Name=\"" + name + "\" AttributeType=\"" + (vector ? "Vector" : "Scalar") +
         "\" Center=\"Node\">" + item + "</Attribute>\n";
}

/// A particle grid: its connectivity in the walls file, its positions in `geometry_file`'s
/// dataset /NAME/POSITIONS.
std::string polyvertexGrid(const std::string &name, std::int64_t count, const std::string &walls_file,
                           const std::string &geometry_file, const std::string &positions) {
  std::ostringstream s;
  s << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
    << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << count << "\" NodesPerElement=\"1\">"
    << dataItem(walls_file, "/" + name + "/connectivity", count, 1, "Int", 8) << "</Topology>\n"
    << "<Geometry GeometryType=\"XYZ\">" << dataItem(geometry_file, "/" + name + "/" + positions, count, 3, "Float", 8)
    << "</Geometry>\n";
  return s.str();
}

const char *kIndexHeader = "time,step,step_file,walls_file,fluid_count,wall_count,translation_x,translation_y,"
                           "translation_z,roll,pitch,yaw,center_x,center_y,center_z,r00,r01,r02,r10,r11,r12,r20,"
                           "r21,r22";

} // namespace

XdmfWriter::XdmfWriter(const std::string &output_dir, const FieldSelection &fields, const Vec3 &tank_size,
                       int dimensions, OutputFrame frame)
    : m_dir(output_dir), m_fields(fields), m_tank_size(tank_size), m_dimensions(dimensions), m_frame(frame) {}

std::string XdmfWriter::tankGrid(const TankPose &pose) const {
  // the box's corners (in 2D the rectangle of the particles' plane, y = width / 2), in the frame shown
  const Vec3 &L = m_tank_size;
  const double y = 0.5 * L.y;
  const std::vector<Vec3> corners =
      m_dimensions == 2 ? std::vector<Vec3>{{0, y, 0}, {L.x, y, 0}, {L.x, y, L.z}, {0, y, L.z}}
                        : std::vector<Vec3>{{0, 0, 0}, {L.x, 0, 0}, {L.x, L.y, 0}, {0, L.y, 0},
                                            {0, 0, L.z}, {L.x, 0, L.z}, {L.x, L.y, L.z}, {0, L.y, L.z}};
  std::ostringstream s;
  s.precision(12);
  const bool plane = m_dimensions == 2;
  s << "<Grid Name=\"tank\" GridType=\"Uniform\">\n"
    << "<Topology TopologyType=\"" << (plane ? "Quadrilateral" : "Hexahedron") << "\" NumberOfElements=\"1\">"
    << "<DataItem Dimensions=\"1 " << corners.size() << "\" NumberType=\"Int\" Format=\"XML\">"
    << (plane ? "0 1 2 3" : "0 1 2 3 4 5 6 7") << "</DataItem></Topology>\n"
    << "<Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << corners.size()
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">";
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec3 p = m_frame == OutputFrame::Earth ? pose.toEarth(corners[k]) : corners[k];
    s << (k ? " " : "") << p.x << " " << p.y << " " << p.z;
  }
  s << "</DataItem></Geometry>\n</Grid>\n";
  return s.str();
}

std::string XdmfWriter::grids(const Entry &e) const {
  const FieldOutputRecord &r = e.record;
  std::ostringstream s;
  s.precision(12);
  s << "<Grid Name=\"step_" << r.step << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
    << "<Time Value=\"" << r.time << "\"/>\n"
    << "<Information Name=\"tank_pose\" Value=\"translation " << e.pose.translation.x << " " << e.pose.translation.y
    << " " << e.pose.translation.z << " roll_pitch_yaw_rad " << e.pose.euler_angles.x << " " << e.pose.euler_angles.y
    << " " << e.pose.euler_angles.z << "\"/>\n";
  const bool earth = m_frame == OutputFrame::Earth;
  s << polyvertexGrid("fluid", r.fluid_count, r.walls_file, r.step_file, earth ? "position_earth" : "position");
  const std::int64_t n = r.fluid_count;
  if (m_fields.velocity)
    s << attribute("velocity", true,
                   dataItem(r.step_file, earth ? "/fluid/velocity_earth" : "/fluid/velocity", n, 3, "Float", 8));
  if (m_fields.pressure) s << attribute("pressure", false, dataItem(r.step_file, "/fluid/pressure", n, 1, "Float", 8));
  if (m_fields.number_density)
    s << attribute("number_density_ratio", false,
                   dataItem(r.step_file, "/fluid/number_density_ratio", n, 1, "Float", 8));
  if (m_fields.kind) s << attribute("kind", false, dataItem(r.step_file, "/fluid/kind", n, 1, "UChar", 1));
  if (m_fields.owner) s << attribute("owner", false, dataItem(r.step_file, "/fluid/owner", n, 1, "Int", 4));
  if (m_fields.id) s << attribute("id", false, dataItem(r.step_file, "/fluid/id", n, 1, "Int", 8));
  s << "</Grid>\n";
  const std::int64_t m = r.wall_count;
  s << (earth ? polyvertexGrid("wall", m, r.walls_file, r.step_file, "position_earth")
              : polyvertexGrid("wall", m, r.walls_file, r.walls_file, "position"));
  if (m_fields.pressure) s << attribute("pressure", false, dataItem(r.step_file, "/wall/pressure", m, 1, "Float", 8));
  if (m_fields.kind) s << attribute("kind", false, dataItem(r.step_file, "/wall/kind", m, 1, "UChar", 1));
  if (m_fields.id) s << attribute("id", false, dataItem(r.walls_file, "/wall/id", m, 1, "Int", 8));
  s << "</Grid>\n";
  s << tankGrid(e.pose);
  s << "</Grid>\n";
  return s.str();
}

void XdmfWriter::writeDescriptor() const {
  const std::string path = m_dir + "/fields.xmf", temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"mpslosh\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Entry &e : m_records) out << grids(e);
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw Error("cannot write " + temporary);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) throw Error("cannot rename " + temporary + " to " + path);
}

void XdmfWriter::writeIndex() const {
  std::ofstream out(m_dir + "/fields_index.csv");
  out.precision(12);
  out << kIndexHeader << "\n";
  for (const Entry &e : m_records) {
    const FieldOutputRecord &r = e.record;
    out << r.time << "," << r.step << "," << r.step_file << "," << r.walls_file << "," << r.fluid_count << ","
        << r.wall_count << "," << e.pose.translation.x << "," << e.pose.translation.y << "," << e.pose.translation.z
        << "," << e.pose.euler_angles.x << "," << e.pose.euler_angles.y << "," << e.pose.euler_angles.z;
    out << "," << e.pose.center.x << "," << e.pose.center.y << "," << e.pose.center.z;
    for (double r : e.pose.rotation.a) out << "," << r;
    out << "\n";
  }
  out.flush();
  if (!out) throw Error("cannot write " + m_dir + "/fields_index.csv");
}

void XdmfWriter::add(const FieldOutputRecord &record, const TankPose &pose) {
  m_records.push_back({record, pose});
  writeDescriptor();
  writeIndex();
}

void XdmfWriter::restore(long last_step) {
  std::ifstream in(m_dir + "/fields_index.csv");
  std::string line;
  if (!std::getline(in, line)) return; // no earlier outputs
  m_records.clear();
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    Entry e;
    FieldOutputRecord &r = e.record;
    s >> r.time >> r.step >> r.step_file >> r.walls_file >> r.fluid_count >> r.wall_count >> e.pose.translation.x >>
        e.pose.translation.y >> e.pose.translation.z >> e.pose.euler_angles.x >> e.pose.euler_angles.y >>
        e.pose.euler_angles.z;
    if (!s) throw Error("cannot read " + m_dir + "/fields_index.csv: bad line '" + line + "'");
    // the tank's centre and rotation: columns an index of an earlier build lacks (then the tank
    // outline can be drawn in the tank frame only)
    TankPose placed;
    s >> placed.center.x >> placed.center.y >> placed.center.z;
    for (double &a : placed.rotation.a) s >> a;
    if (s) {
      e.pose.center = placed.center;
      e.pose.rotation = placed.rotation;
    } else if (m_frame == OutputFrame::Earth) {
      throw Error("cannot read " + m_dir + "/fields_index.csv: no tank rotation in line '" + line +
                  "' (an earlier build's index): restart it with -output_frame tank");
    }
    e.pose.time = r.time;
    if (r.step <= last_step) m_records.push_back(e);
  }
  writeDescriptor();
  writeIndex();
}

} // namespace mps
