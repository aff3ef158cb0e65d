// `mpirun sgfpt tune` (docs/tuning.md, "Speed"): an evaluation's scenarios spread over the ranks.
// Every rank drives the same optimizer; each runs its share of the scenarios and the rows of all
// are gathered on every rank, so that each takes the same next point (tune::ScenarioSpread).
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include <sgfpt/io/console.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::cli {
namespace {

class MpiSpread final : public tune::ScenarioSpread {
 public:
  MpiSpread() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // collectives from the main thread only
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSpread() override { MPI_Finalize(); }
  MpiSpread(const MpiSpread&) = delete;
  MpiSpread& operator=(const MpiSpread&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  int exchange(std::vector<double>& rows, std::size_t width, const std::vector<int>& owner, int status) const override {
    int worst = 0;
    MPI_Allreduce(&status, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (worst != 0) return worst;  // nothing to gather: every rank stops
    // Every rank's whole table (small: scenarios x a few numbers), each row taken from its owner.
    std::vector<double> all(rows.size() * static_cast<std::size_t>(size_));
    MPI_Allgather(rows.data(), static_cast<int>(rows.size()), MPI_DOUBLE, all.data(), static_cast<int>(rows.size()),
                  MPI_DOUBLE, MPI_COMM_WORLD);
    for (std::size_t i = 0; i < owner.size(); ++i)
      std::copy_n(&all[static_cast<std::size_t>(owner[i]) * rows.size() + i * width], width, &rows[i * width]);
    return 0;
  }

  [[noreturn]] void abort(const std::string& message, int code) const override {
    io::print_quietly(stderr, message + "\n");
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return
  }

  std::pair<long, long> extremes(long value) const override {
    long least = 0, greatest = 0;
    MPI_Allreduce(&value, &least, 1, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(&value, &greatest, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
    return {least, greatest};
  }

  void broadcast(std::vector<double>& data) const override {
    long n = static_cast<long>(data.size());
    MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    data.resize(static_cast<std::size_t>(n));
    MPI_Bcast(data.data(), static_cast<int>(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }

 private:
  int rank_ = 0, size_ = 1;
};

const bool registered = (tune::mpi_spread() = [] { return std::unique_ptr<tune::ScenarioSpread>(new MpiSpread); }, true);

}  // namespace
}  // namespace sgfpt::cli
