/// @file
/// `mpirun -n R sgfpt suite ...` (built with -DSGFPT_MPI=ON): rank 0 validates, prepares DIR,
/// hands out run indices one at a time on request (dynamic scheduling: runs differ in cost),
/// shows the progress and assembles summary.csv in run order; ranks 1..R-1 run what they are
/// given, each on `-j` OpenMP threads that take turns at the request/response exchange. DIR must
/// be on a file system every rank sees. With R = 1 this is the threaded run.
#pragma once

#include <filesystem>

#include <sgfpt/suite/mpi_launch.hpp>  // mpi_launched()
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::suite {

/// Loads the suite on every rank (only rank 0 reports its errors) and runs it; every rank
/// returns the same exit code.
/// A signal stops the dispatch: ranks finish (or abandon) their runs and every rank returns
/// 128 + the signal.
int run_suite_mpi(const std::filesystem::path& suite_file, const SuiteOptions& o,
                  long max_runs = kDefaultMaxRuns);

}  // namespace sgfpt::suite
