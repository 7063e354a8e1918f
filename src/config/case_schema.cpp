#include "config/case_schema.hpp"

#include <algorithm>
#include <cctype>

namespace mps {

namespace {

std::vector<CaseKey> buildKeys() {
  std::vector<CaseKey> keys = {
      {"tank_length", "m", "tank extent along x (tank frame: origin at a bottom corner, z up)"},
      {"tank_width", "m", "tank extent along y"},
      {"tank_height", "m", "tank extent along z"},
      {"fluid_depth", "m", "still water from z = 0 to this depth (or give fluid.box)"},
      {"fluid_box", "m", "block of fluid [x0, y0, z0, x1, y1, z1] (dam break)"},
      {"fluid_density", "kg/m^3", "density rho (default 1000)"},
      {"fluid_viscosity", "m^2/s", "kinematic viscosity nu (default 1e-6)"},
      {"gravity", "m/s^2", "gravitational acceleration, along -z of the earth frame (default 9.81)"},
      {"particles_spacing", "m", "initial particle distance l0"},
      {"particles_skin", "l0", "halo and neighbour-cell margin beyond re_laplacian (default 0.5)"},
      {"time_end", "s", "simulated time to reach"},
      {"time_dt", "s", "time step (the largest one when time.courant limits it)"},
      {"time_courant", "-", "dt <= courant l0 / max |u| of the fluid, adapted every step (default 0.2; 0 = fixed dt)"},
      {"motion_omega", "rad/s", "default circular frequency of every DOF"},
      {"motion_center", "m", "rotation centre in the tank frame (default: tank centre)"},
      {"motion_file", "-", "time series of the motion: columns time (s) and any of surge sway heave (m), roll pitch "
                           "yaw (deg); path relative to the case file's folder"},
      {"output_dir", "-", "output folder (default out/<case name>)"},
      {"output_every", "s", "field output interval, HDF5 + XDMF (0 = none, no I/O time)"},
      {"output_fields", "-", "fields written besides position (default all: velocity, pressure, number_density, kind, owner, id)"},
      {"output_checkpoint_every", "s", "checkpoint interval (default 0: only at the end and on SIGTERM/SIGUSR1)"},
      {"output_checkpoint_wall_minutes", "min", "a checkpoint after this much wall-clock time since the last one "
                                               "(default 30; 0 = off): a killed job loses at most that much"},
      {"output_checkpoint_keep", "-", "newest checkpoints kept in OUTPUT_DIR/checkpoints (default 2)"},
      {"output_probe_every", "s", "probe sampling interval (0 = every step, default)"},
      {"output_probe_mode", "-", "wall: wetted wall particles in the sensor's footprint, pressure carried to the probe "
                                 "point (default); sphere: kernel-weighted mean of every particle within probe_radius"},
      {"output_probe_footprint", "l0", "radius of the sensor's footprint disc on the wall (default 1)"},
      {"output_probe_radius", "l0", "radius of the probe averaging sphere of probe_mode sphere (default 2.1)"},
      {"output_progress_every", "steps", "progress line interval (default: about 1% of the run)"},
      {"mps_re_gradient", "l0", "support radius for number density, gradient, divergence (default 2.1)"},
      {"mps_re_laplacian", "l0", "support radius for the Laplacian (default 4.01)"},
      {"mps_gamma", "-", "mixed-source PPE blending, eq. 8 (default 0.01)"},
      {"mps_density_time_scale", "s", "time scale tau of eq. 8's density term, the same for every step (default 0: time.dt)"},
      {"mps_surface_low", "n0", "below this number density ratio a particle is surface (default 0.8)"},
      {"mps_surface_high", "n0", "at or above this ratio a particle is interior (default 0.97)"},
      {"mps_surface_asymmetry", "|F|0", "between the two, surface if |F| exceeds this times |F|0 (default 0.9)"},
      {"mps_collision_distance", "l0", "collision model: pairs closer than this push apart (default 0.5; 0 = off)"},
      {"mps_collision_restitution", "-", "collision model restitution coefficient (default 0.2)"},
      {"mps_gradient", "-", "pressure gradient pair term: conservative (eq. 5, P_i + P_j) or minimum (P_j - min P)"},
      {"mps_clamp_negative_pressure", "-", "true: set negative pressures to 0 after each solve (default true)"},
      {"parallel_partitioner", "-", "cells to ranks: metis (graph partition, default) or slabs (along x)"},
      {"parallel_rebalance_threshold", "-", "repartition when max/mean work per rank exceeds this (default 1.1; 0 = never)"},
      {"parallel_rebalance_interval", "steps", "at least this many steps between repartitions (default 50)"},
  };
  const char *dofs[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  const char *units[] = {"m", "m", "m", "deg", "deg", "deg"};
  for (int d = 0; d < 6; ++d) {
    std::string base = std::string("motion_") + dofs[d];
    keys.push_back({base + "_amplitude", units[d], std::string(dofs[d]) + " amplitude: value = amplitude sin(omega t + phase)"});
    keys.push_back({base + "_omega", "rad/s", std::string(dofs[d]) + " circular frequency (default motion.omega)"});
    keys.push_back({base + "_phase", "deg", std::string(dofs[d]) + " phase (default 0)"});
  }
  keys.push_back({"probes_*", "m", "a named pressure probe at [x, y, z] on a wall, tank frame"});
  keys.push_back({"gauges_*", "m", "a named wave-elevation gauge at [x, y], tank frame: free-surface height there"});
  keys.push_back({"ppe_*", "-", "any PETSc KSP/PC option of the pressure solver, e.g. ppe.ksp_rtol"});
  return keys;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool startsWith(const std::string &s, const std::string &prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

} // namespace

const std::vector<CaseKey> &caseKeys() {
  static const std::vector<CaseKey> keys = buildKeys();
  return keys;
}

bool isKnownCaseKey(const std::string &flat_key) {
  const std::string key = lower(flat_key);
  for (const CaseKey &k : caseKeys()) {
    if (k.name.back() == '*') {
      const std::string prefix = k.name.substr(0, k.name.size() - 1);
      if (startsWith(key, prefix) && key.size() > prefix.size()) return true;
    } else if (key == k.name) {
      return true;
    }
  }
  return false;
}

bool isInCaseSection(const std::string &flat_key) {
  static const char *sections[] = {"tank_", "fluid_", "particles_", "time_", "motion_", "output_", "mps_", "probes_",
                                   "gauges_", "parallel_"};
  const std::string key = lower(flat_key);
  if (key == "gravity") return true;
  for (const char *s : sections)
    if (startsWith(key, s)) return true;
  return false;
}

} // namespace mps
