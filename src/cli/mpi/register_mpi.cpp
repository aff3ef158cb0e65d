// sgfpt_cli_mpi (sgfpt::cli_mpi): registers the MPI scheduler of suites before main runs. With
// sgfpt_cli it makes `sgfpt-mpi`, or a user's own command that spreads suites over MPI ranks.
// `sgfpt` itself has no MPI: OpenMPI's dozen shared libraries were most of its start-up; under
// mpirun it hands over to `sgfpt-mpi`.
#include <sgfpt/suite/mpi/suite_mpi.hpp>

namespace {
const bool registered = (sgfpt::suite::mpi_suite_runner() = &sgfpt::suite::run_suite_mpi, true);
}  // namespace
