/// @file
/// One experiment: the control cycle (docs/model.md §6) driving any registered plant
/// through an integrator under any registered law, with rows streamed to a sink and the run's
/// status (docs/model.md §10). Simulation is the plant-independent handle; SimulationOf<P>
/// (sgfpt/simulation_impl.hpp) is the compiled loop of one plant.
#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <sgfpt/config.hpp>
#include <sgfpt/metrics.hpp>

namespace sgfpt {

/// How a run ended (docs/model.md §10): ok, or why the simulation stopped.
enum class RunStatus { ok, diverged, singular, domain_error };
const char* to_string(RunStatus s);  ///< the status's name in summary.json

/// One row of series.csv: cycle k's values. The spans point into the simulation's buffer and
/// are valid during RowSink::row only (copy what you keep).
struct Row {
  long k = 0;  ///< the control cycle
  double t = 0.0;  ///< t_k, s
  int n = 0;                       ///< joints
  std::span<const double> values;  ///< every column after t, in the order of the header
  std::size_t response_at = 0;     ///< offset of ddq*_real in values
  std::size_t Q_at = 0;            ///< offset of Q* in values

  std::span<const double> x() const { return values.first(2 * static_cast<std::size_t>(n)); }  ///< q1..qn, dq1..dqn
  std::span<const double> q() const { return group(0); }  ///< q1..qn
  std::span<const double> dq() const { return group(1); }  ///< dq1..dqn
  std::span<const double> q_nominal() const { return group(2); }  ///< the nominal q
  std::span<const double> response() const { return values.subspan(response_at, width()); }  ///< ddq*_real
  std::span<const double> Q() const { return values.subspan(Q_at, width()); }  ///< Q*
  /// The g-th group of n columns (for fpt: 0 q, 1 dq, 2 q_nom, 3 ddq_des, 4 ddq_def, 5 ddq_real,
  /// 6 Q, 7 alpha, 8 buffer).
  std::span<const double> group(std::size_t g) const { return values.subspan(g * width(), width()); }

 private:
  std::size_t width() const { return static_cast<std::size_t>(n); }
};

/// Where a simulation's rows go (series.csv, an accuracy study's trajectory, a test).
class RowSink {
 public:
  virtual ~RowSink() = default;
  /// One row, valid during the call only. An exception (a failed write) stops the run there: it
  /// leaves Simulation::step / run (and batch::run), and the simulation is not to be stepped on.
  virtual void row(const Row& r) = 0;
};

/// The summary of a run (summary.json, docs/model.md §10): its metrics (the MetricValues it is)
/// over the window t_k >= metrics.from, and `whole_run` over every cycle (§16.2).
struct RunSummary : MetricValues {
  RunStatus status = RunStatus::ok;  ///< how it ended
  std::string message;  ///< why, when not ok
  double t_end = 0.0;  ///< the time reached, s
  long control_steps = 0;  ///< control cycles run
  long integrator_steps = 0;  ///< integrator steps, summed
  long rhs_evaluations = 0;  ///< right-hand side evaluations
  MetricValues whole_run;  ///< the metrics over every cycle, t_k >= 0 (summary.json's `*_run`)
  std::vector<double> final_state;    ///< q1..qn, dq1..dqn
  double wall_time_s = 0.0;  ///< the run's wall time, s
};

/// The compiled loop of one plant behind the plant-independent handle.
class SimulationBase {
 public:
  virtual ~SimulationBase() = default;
  /// @{
  /// As Simulation's members of the same name.
  virtual bool step(RowSink* sink) = 0;
  virtual void run_loop(RowSink* sink, const std::atomic<bool>* stop) = 0;
  virtual void drive_open_loop(std::span<const double> inputs) = 0;
  virtual bool finished() const = 0;
  virtual long cycle() const = 0;
  virtual long cycles_total() const = 0;
  virtual int joints() const = 0;
  virtual std::span<const double> state() const = 0;
  virtual const std::vector<std::string>& header() const = 0;
  virtual RunSummary summary() const = 0;
  /// @}
};

/// One experiment of any registered plant, law and integrator: the plant-independent handle (sgfpt/simulation_impl.hpp has the compiled loop).
class Simulation {
 public:
  /// Throws std::invalid_argument when the plant or the law is not registered, or the law or
  /// model does not apply to the plant (the descriptor reader rejects such configurations).
  explicit Simulation(const ExperimentConfig& config);
  ~Simulation();
  /// @{
  /// Movable, not copyable.
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
/// @}

  /// One control cycle; rows go to sink (may be null) every output.every-th cycle.
  /// Returns false once the run has finished or failed.
  bool step(RowSink* sink) { return impl_->step(sink); }
  /// The whole run, timed. With `stop`, it ends early at the first cycle boundary where *stop is
  /// true (the summary then says "running", finished() is false): how a signal stops a run.
  RunSummary run(RowSink* sink, const std::atomic<bool>* stop = nullptr);

  /// Open loop (accuracy studies): from the next cycle on, cycle k holds the recorded
  /// Q_k = inputs[k n .. k n + n) instead of running the law (whose columns then show zeros),
  /// and the run ends after inputs.size() / n cycles at most. Not copied: `inputs` must outlive
  /// the simulation.
  void drive_open_loop(std::span<const double> inputs) { impl_->drive_open_loop(inputs); }

  bool finished() const { return impl_->finished(); }  ///< the run has finished or failed
  long cycle() const { return impl_->cycle(); }  ///< cycles run so far
  long cycles_total() const { return impl_->cycles_total(); }  ///< the run's N
  int joints() const { return impl_->joints(); }  ///< n
  /// The state x = (q, dq).
  std::span<const double> state() const { return impl_->state(); }  // q1..qn, dq1..dqn
  /// The series columns, "t" first (the pendulum under fpt: kSeriesHeader).
  const std::vector<std::string>& header() const { return impl_->header(); }
  /// The summary so far (final once finished()).
  RunSummary summary() const { return impl_->summary(); }

 private:
  std::unique_ptr<SimulationBase> impl_;
};

}  // namespace sgfpt
