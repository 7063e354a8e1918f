#pragma once
// throwOnPetscError: the one place a PETSc error code becomes a C++ exception (mps::PetscFailure).
// PETSc's own PetscCall handles the codes inside functions that return PetscErrorCode; this is
// for the boundary where C++ code calls such a function. It needs no PETSc header.
#include "core/error.hpp"

#include <string>

namespace mps {

inline void throwOnPetscError(int code, const char *operation) {
  if (code != 0) throw PetscFailure(std::string("PETSc error ") + std::to_string(code) + " in " + operation);
}

} // namespace mps
