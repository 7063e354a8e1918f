#include "core/error.hpp"

#include <mpi.h>

#include <cstdio>

namespace mps {

void abortAll(const std::string &message) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::fprintf(stderr, "mpslosh: fatal error on rank %d: %s\n", rank, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

void abortTogether(const std::string &message, bool is_root) {
  if (is_root) {
    std::fprintf(stderr, "mpslosh: error: %s\n", message.c_str());
    std::fflush(stderr);
  }
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

} // namespace mps
