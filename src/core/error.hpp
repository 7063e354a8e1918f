#pragma once
// Error types. The rule (ARCHITECTURE.md, "Errors"):
//  - a condition every rank sees the same way (bad case file, missing file, diverged solver,
//    a NaN found by the per-step reduction) throws a subclass of mps::Error on every rank;
//    main() catches it, rank 0 prints one line, every rank exits with status 1;
//  - a condition only one rank sees calls mps::abortAll(), which prints and MPI_Aborts.
#include <stdexcept>
#include <string>

namespace mps {

class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A case file or command-line value that is malformed, missing, unknown or out of range.
class ConfigError : public Error {
public:
  using Error::Error;
};

/// The simulation broke down: a diverged pressure solve, a NaN, a particle outside the domain.
class SimulationError : public Error {
public:
  using Error::Error;
};

/// The flow has blown up (a speed no sloshing flow reaches): the state itself is lost, so a
/// smaller step from the last good step would not help and the run stops at once.
class UnstableFlowError : public SimulationError {
public:
  using SimulationError::SimulationError;
};

/// A PETSc call returned an error code.
class PetscFailure : public Error {
public:
  using Error::Error;
};

/// Rank-local fatal error: print `message` prefixed with the rank and abort all ranks.
[[noreturn]] void abortAll(const std::string &message);

/// A failure every rank saw that leaves them unable to go on together (an HDF5 file whose
/// collective close would hang after a failed write): rank 0 prints the one line
/// "mpslosh: error: message", every rank aborts (mpirun's exit status 1).
[[noreturn]] void abortTogether(const std::string &message, bool is_root);

} // namespace mps
