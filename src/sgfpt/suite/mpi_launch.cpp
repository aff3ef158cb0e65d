#include <sgfpt/suite/mpi_launch.hpp>

#include <cstdlib>

namespace sgfpt::suite {

bool mpi_launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSuiteRunner& mpi_suite_runner() {
  static MpiSuiteRunner runner = nullptr;  // constant-initialised: no work before main
  return runner;
}

}  // namespace sgfpt::suite
