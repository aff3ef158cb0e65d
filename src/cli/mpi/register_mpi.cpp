// The `sgfpt-mpi` executable: the `sgfpt` command (sgfpt_cli's objects, main() included) plus
// the MPI scheduler of suites, registered before main runs. `sgfpt` itself has no MPI: OpenMPI's
// dozen shared libraries were most of its start-up; under mpirun it hands over to this one.
#include <sgfpt/suite/mpi/suite_mpi.hpp>

namespace {
const bool registered = (sgfpt::suite::mpi_suite_runner() = &sgfpt::suite::run_suite_mpi, true);
}  // namespace
