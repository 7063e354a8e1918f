#pragma once
// CaseSchema: the keys a case file may hold, in their flattened form (`tank: {length: 1}`
// becomes `tank_length`, as PETSc's YAML loader flattens them). One list serves the YAML
// pre-check, the command-line check and the README's key table.
#include <string>
#include <vector>

namespace mps {

struct CaseKey {
  std::string name;        ///< flattened key, e.g. "tank_length"; "probes_*" means any probe name
  std::string unit;        ///< SI unit or "-"
  std::string description; ///< one line for the README
};

/// Every key a case may set. Keys under `ppe_` pass to PETSc's pressure solver.
const std::vector<CaseKey> &caseKeys();

/// True when `flat_key` is a case key: listed, a probe (`probes_NAME`), a gauge (`gauges_NAME`) or a
/// solver option (`ppe_...`).
bool isKnownCaseKey(const std::string &flat_key);

/// True when `flat_key` lies in one of the case file's sections (tank_, fluid_, motion_, ...),
/// so that a command-line option of that shape must be a known key.
bool isInCaseSection(const std::string &flat_key);

} // namespace mps
