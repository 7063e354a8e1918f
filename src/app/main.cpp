// mpslosh: MPS simulation of liquid sloshing in a 3D rectangular tank under prescribed 6-DOF
// motion. Usage: mpirun -np N mpslosh CASE.yaml [-key value ...]
//        mpslosh -print_case_keys markdown|json   (the table of case keys; docs/case-file.md's is the markdown)
//
// main() owns MPI and PETSc start-up and shutdown and the error policy (ARCHITECTURE.md):
// an mps::Error is thrown on every rank alike, printed once by rank 0, and ends the run with
// exit status 1; any other exception is taken as rank-local and aborts all ranks.
#include "config/case_config.hpp"
#include "config/case_key.hpp"
#include "config/yaml_precheck.hpp"
#include "core/communicator.hpp"
#include "core/error.hpp"
#include "solver/simulation_run.hpp"

#include <mpi.h>
#include <petscsys.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

const char *const kUsage = "usage: mpirun -np N mpslosh CASE.yaml [-key value ...]\n"
                           "  every case key can be overridden as -section_key value (e.g. -time_end 2);\n"
                           "  -ppe_ksp_* and -ppe_pc_* options reach the pressure solver; see docs/case-file.md\n"
                           "  -dry_run sets the case up without a step or a file and prints its layout as JSON\n"
                           "  -help lists every case key and solver option, sets the case up, takes no step\n"
                           "       mpslosh -print_case_keys markdown|json   prints the table of case keys\n";

void printOnce(int rank, const std::string &message) {
  if (rank == 0) {
    std::fprintf(stderr, "%s\n", message.c_str());
    std::fflush(stderr);
  }
}

/// PETSc reads the case through its YAML loader, placed before the user's options so that
/// options given on the command line win over the file.
std::vector<char *> petscArguments(int argc, char **argv, std::string &yaml_flag, std::string &case_file) {
  std::vector<char *> args{argv[0], yaml_flag.data(), case_file.data()};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  return args;
}

/// -print_case_keys FORMAT: the key table as markdown or json, printed by rank 0 (no PETSc needed).
int printCaseKeys(int rank, const std::string &format) {
  if (format != "markdown" && format != "json") {
    printOnce(rank, "mpslosh: error: -print_case_keys prints 'markdown' or 'json', got '" + format + "'");
    return 1;
  }
  if (rank == 0) std::fputs((format == "json" ? mps::caseKeysJson() : mps::caseKeysMarkdown()).c_str(), stdout);
  return 0;
}

int run(const std::string &case_file, const mps::Communicator &comm) {
  try {
    mps::rejectUnknownCaseOptions();
    const mps::CaseConfig config = mps::readCaseConfig(case_file);
    mps::runSimulation(config, comm);
    return 0;
  } catch (const mps::PetscFailure &e) { // PETSc may fail on one rank only: the others would wait
    mps::abortAll(e.what());
  } catch (const mps::Error &e) {
    printOnce(comm.rank(), std::string("mpslosh: error: ") + e.what());
    return 1;
  } catch (const std::exception &e) {
    mps::abortAll(std::string("unexpected error: ") + e.what());
  }
}

} // namespace

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (argc >= 2 && std::strcmp(argv[1], "-print_case_keys") == 0) {
    const int status = printCaseKeys(rank, argc > 2 ? argv[2] : "markdown");
    MPI_Finalize();
    return status;
  }
  if (argc < 2 || argv[1][0] == '-') {
    printOnce(rank, std::string("mpslosh: error: no case file given\n") + kUsage);
    MPI_Finalize();
    return 1;
  }
  std::string case_file = argv[1];
  std::string problem;
  try {
    mps::precheckCaseFile(case_file);
  } catch (const mps::Error &e) {
    problem = e.what();
  }
  // the ranks agree before any returns, even if the file reads differently on some nodes
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int candidate = problem.empty() ? size : rank, reporter = size; // the lowest failing rank reports
  MPI_Allreduce(&candidate, &reporter, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (reporter < size) {
    if (rank == reporter) std::fprintf(stderr, "mpslosh: error: %s\n", problem.c_str());
    MPI_Finalize();
    return 1;
  }
  std::string yaml_flag = "-options_file_yaml";
  std::vector<char *> args = petscArguments(argc, argv, yaml_flag, case_file);
  int petsc_argc = static_cast<int>(args.size()) - 1;
  char **petsc_argv = args.data();
  if (PetscInitialize(&petsc_argc, &petsc_argv, nullptr, kUsage) != 0) {
    printOnce(rank, "mpslosh: error: PETSc could not start (see the message above)");
    MPI_Finalize();
    return 1;
  }
  int status = 0;
  {
    const mps::Communicator comm(PETSC_COMM_WORLD);
    status = run(case_file, comm);
  }
  PetscFinalize();
  MPI_Finalize();
  return status;
}
