#include <sgfpt/suite/mpi_launch.hpp>

#include <algorithm>
#include <cstdlib>

namespace sgfpt::suite {

bool mpi_launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

long launched_ranks() {
  long ranks = 0;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) ranks = std::max(ranks, std::strtol(s, nullptr, 10));
  if (const char* r = std::getenv("PMIX_RANK")) ranks = std::max(ranks, std::strtol(r, nullptr, 10) + 1);
  return ranks;
}

MpiSuiteRunner& mpi_suite_runner() {
  static MpiSuiteRunner runner = nullptr;  // constant-initialised: no work before main
  return runner;
}

}  // namespace sgfpt::suite
