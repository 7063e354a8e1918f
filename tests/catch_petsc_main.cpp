// Catch2 main for mpslosh tests: starts MPI and PETSc around the Catch2 session and reduces
// the result over all ranks, so that every rank reports the same verdict and a failure on
// one rank fails the test everywhere. Arguments after "--petsc" go to PETSc, the rest to Catch2.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <mpi.h>
#include <petscsys.h>

#include <cstring>
#include <vector>

int main(int argc, char **argv) {
  std::vector<char *> catch_args{argv[0]}, petsc_args{argv[0]};
  bool to_petsc = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--petsc") == 0) {
      to_petsc = true;
      continue;
    }
    (to_petsc ? petsc_args : catch_args).push_back(argv[i]);
  }
  MPI_Init(&argc, &argv);
  int petsc_argc = static_cast<int>(petsc_args.size());
  char **petsc_argv = petsc_args.data();
  if (PetscInitialize(&petsc_argc, &petsc_argv, nullptr, nullptr) != 0) return 1;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);

  Catch::Session session;
  int failed = session.applyCommandLine(static_cast<int>(catch_args.size()), catch_args.data());
  if (failed == 0) failed = session.run();

  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (any_failed != 0 && failed == 0) std::printf("rank %d: passed here, but another rank failed\n", rank);
  PetscFinalize();
  MPI_Finalize();
  return any_failed != 0 ? 1 : 0;
}
