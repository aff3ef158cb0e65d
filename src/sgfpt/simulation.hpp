// One experiment: the control cycle of SPEC 6 driving the plant through a fixed-step
// integrator, with rows streamed to a sink and the run's status (SPEC 1, 10).
#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <string>
#include <variant>

#include "integrators/euler.hpp"
#include "integrators/rk4.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "sgfpt/config.hpp"
#include "sgfpt/controller.hpp"
#include "sgfpt/metrics.hpp"
#include "sgfpt/plant/pendulum.hpp"
#include "sgfpt/plant/pendulum_ode.hpp"
#include "sgfpt/trajectory.hpp"

namespace sgfpt {

enum class RunStatus { ok, diverged, singular, domain_error };
const char* to_string(RunStatus s);

// One row of series.csv (SPEC 10): cycle k's values.
struct Row {
  long k = 0;
  double t = 0.0;
  Vec4 x;                  // state at t_k
  Vec2 q_nominal;          // qN(t_k)
  ControlOutput control;   // ddqDes_k, r_k, Q_k, α, buffer
  Vec2 response;           // f_k
};

class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void row(const Row& r) = 0;
};

struct RunSummary {
  RunStatus status = RunStatus::ok;
  std::string message;
  double t_end = 0.0;
  long control_steps = 0;
  long integrator_steps = 0;
  long rhs_evaluations = 0;
  Vec2 max_abs_error = Vec2::Zero();
  Vec2 rms_error = Vec2::Zero();
  long metric_samples = 0;
  Vec4 final_state = Vec4::Zero();
  double wall_time_s = 0.0;
};

class Simulation {
 public:
  explicit Simulation(const ExperimentConfig& config);

  // One control cycle; rows go to sink (may be null) every output.every-th cycle.
  // Returns false once the run has finished or failed.
  bool step(RowSink* sink);
  // The whole run, timed. With `stop`, it ends early at the first cycle boundary where *stop is
  // true (the summary then says "running", finished() is false): how a signal stops a run.
  RunSummary run(RowSink* sink, const std::atomic<bool>* stop = nullptr);

  // Open loop (SPEC 12, accuracy studies): from the next cycle on, cycle k holds the recorded
  // Q_k = inputs[k] instead of running the controller (whose rows then show zero ddqDes, r, α
  // and buffer), and the run ends after inputs.size() cycles at most. Not copied: `inputs`
  // must outlive the simulation.
  void drive_open_loop(std::span<const Vec2> inputs);

  bool finished() const { return done_; }
  long cycle() const { return k_; }
  long cycles_total() const { return N_; }
  const Vec4& state() const { return x_; }
  // The summary so far (final once finished()).
  RunSummary summary() const;

 private:
  bool fail(RunStatus s, std::string message);
  // Integrates x over [t, t + T] under rhs_.Q; false with a run status set on failure.
  bool integrate(Vec4& x, long k, double t);
  ControlOutput recorded_input(long k) const;

  ExperimentConfig c_;
  NominalTrajectory nominal_;
  Controller controller_;
  TrackingMetrics metrics_;
  PendulumRhs rhs_;
  // Chosen once from the Config; visited once per control cycle, never per substep.
  std::variant<Euler, SemiImplicitEuler, Rk4, std::unique_ptr<SundialsStepper>> integrator_;
  long N_, substeps_, k_ = 0, integrator_steps_ = 0;
  double T_, dt_;
  Vec4 x_;
  Vec2 f_prev_ = Vec2::Zero();
  bool done_ = false;
  bool open_loop_ = false;
  std::span<const Vec2> inputs_;
  RunStatus status_ = RunStatus::ok;
  std::string message_;
};

}  // namespace sgfpt
