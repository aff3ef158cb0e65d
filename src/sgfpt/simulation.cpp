#include "sgfpt/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>

namespace sgfpt {
namespace {

constexpr double kMaxRate = 1e6;  // SPEC 1: |dq| above this is divergence

template <class V>
bool finite(const V& v) { return v.allFinite(); }

std::string at_time(long k, double t) {
  return " in control cycle " + std::to_string(k) + " (t = " + std::to_string(t) + " s)";
}

}  // namespace

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::diverged: return "diverged";
    case RunStatus::singular: return "singular";
    case RunStatus::domain_error: return "domain_error";
  }
  return "?";
}

long control_cycle_count(double duration, double period) {
  const double n = duration / period;
  const double r = std::round(n);
  return static_cast<long>(std::fabs(n - r) <= 1e-9 * r ? r : std::floor(n));
}

long substeps_per_period(double period, double step) {
  return static_cast<long>(std::llround(period / step));
}

Simulation::Simulation(const ExperimentConfig& config)
    : c_(config),
      nominal_(config.trajectory),
      controller_(config),
      metrics_(config.metrics_from),
      N_(control_cycle_count(config.duration, config.controller.period)),
      substeps_(substeps_per_period(config.controller.period, config.integrator.step)),
      T_(config.controller.period),
      dt_(config.integrator.step),
      x_(config.initial_q[0], config.initial_q[1], config.initial_qdot[0],
         config.initial_qdot[1]) {
  rhs_.params = config.plant;
  switch (config.integrator.kind) {
    case IntegratorKind::euler: integrator_ = Euler{}; break;
    case IntegratorKind::semi_implicit_euler: integrator_ = SemiImplicitEuler{}; break;
    case IntegratorKind::rk4: integrator_ = Rk4{}; break;
    case IntegratorKind::cvode:
    case IntegratorKind::arkode:
      integrator_ = std::make_unique<SundialsStepper>(config.integrator, config.plant);
      break;
  }
  done_ = N_ <= 0;
}

bool Simulation::fail(RunStatus s, std::string message) {
  status_ = s;
  message_ = std::move(message);
  done_ = true;
  return false;
}

bool Simulation::step(RowSink* sink) {
  if (done_) return false;
  const long k = k_;
  const double t = static_cast<double>(k) * T_;
  const Vec2 q = x_.head<2>(), dq = x_.tail<2>();
  const NominalSample nominal = nominal_.at(t);

  const ControlOutput u =
      open_loop_ ? recorded_input(k) : controller_.step(k, nominal, q, dq, f_prev_);
  if (!u.in_domain)
    return fail(RunStatus::domain_error,
                "the sigmoid's argument left its domain" + at_time(k, t));
  if (!finite(u.desired) || !finite(u.deformed) || !finite(u.Q))
    return fail(RunStatus::diverged, "a control signal is not finite" + at_time(k, t));

  // Zero-order hold: Q_k is constant while the plant is integrated over [t_k, t_{k+1}].
  rhs_.Q = u.Q;
  Vec4 x = x_;
  if (!integrate(x, k, t)) return false;

  // The response observed for r_k (SPEC 7).
  Vec2 f = Vec2::Zero();
  bool singular = false;
  switch (c_.controller.response) {
    case Response::end_of_cycle:
      f = pendulum_acceleration(c_.plant, x[0], x[2], x[3], u.Q, singular);
      break;
    case Response::start_of_cycle:
      f = pendulum_acceleration(c_.plant, x_[0], x_[2], x_[3], u.Q, singular);
      break;
    case Response::mean:
      f = (x.tail<2>() - x_.tail<2>()) / T_;
      break;
  }
  if (singular)
    return fail(RunStatus::singular,
                "the observed response met |sin q1| < 1e-9" + at_time(k, t));
  if (!finite(f))
    return fail(RunStatus::diverged, "the observed response is not finite" + at_time(k, t));

  metrics_.add(t, nominal.q - q);
  if (sink && k % c_.output_every == 0) {
    Row row;
    row.k = k; row.t = t; row.x = x_; row.q_nominal = nominal.q;
    row.control = u; row.response = f;
    sink->row(row);
  }
  x_ = x;
  f_prev_ = f;
  k_ = k + 1;
  if (k_ >= N_) done_ = true;
  return !done_;
}

void Simulation::drive_open_loop(std::span<const Vec2> inputs) {
  open_loop_ = true;
  inputs_ = inputs;
  N_ = std::min(N_, static_cast<long>(inputs.size()));
  if (k_ >= N_) done_ = true;
}

ControlOutput Simulation::recorded_input(long k) const {
  ControlOutput u;
  u.desired = u.deformed = u.alpha = u.buffer = Vec2::Zero();
  u.Q = inputs_[static_cast<std::size_t>(k)];
  return u;
}

bool Simulation::integrate(Vec4& x, long k, double t) {
  const bool ok = std::visit([&](auto& integrator) {
    using I = std::decay_t<decltype(integrator)>;
    if constexpr (std::is_same_v<I, std::unique_ptr<SundialsStepper>>) {
      std::string why;
      if (integrator->advance(rhs_.Q, t, static_cast<double>(k + 1) * T_, x, why)) return true;
      if (integrator->singular())
        return fail(RunStatus::singular, "the plant met |sin q1| < 1e-9" + at_time(k, t));
      return fail(RunStatus::diverged, "the integrator failed" + at_time(k, t) + ": " + why);
    } else {
      // rhs_ is the fixed-step integrators' system only; SUNDIALS has its own (above), which
      // stops the integration at a singular evaluation.
      for (long i = 0; i < substeps_; ++i) integrator.step(rhs_, x, dt_);
      integrator_steps_ += substeps_;
      if (rhs_.singular)
        return fail(RunStatus::singular, "the plant met |sin q1| < 1e-9" + at_time(k, t));
      return true;
    }
  }, integrator_);
  if (!ok) return false;
  if (!finite(x) || std::fabs(x[2]) > kMaxRate || std::fabs(x[3]) > kMaxRate)
    return fail(RunStatus::diverged,
                "the state is not finite or |dq| > 1e6 after integration" + at_time(k, t));
  return true;
}

RunSummary Simulation::run(RowSink* sink, const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  if (stop == nullptr) {
    while (step(sink)) {}
  } else {
    while (!stop->load(std::memory_order_relaxed) && step(sink)) {}
  }
  RunSummary s = summary();
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

RunSummary Simulation::summary() const {
  RunSummary s;
  s.status = status_;
  s.message = status_ == RunStatus::ok
                  ? (done_ ? "completed " : "running: ") + std::to_string(k_) + " control cycles"
                  : message_;
  s.t_end = static_cast<double>(k_) * T_;
  s.control_steps = k_;
  if (const auto* sun = std::get_if<std::unique_ptr<SundialsStepper>>(&integrator_)) {
    s.integrator_steps = (*sun)->steps();
    s.rhs_evaluations = (*sun)->rhs_evaluations();
  } else {
    s.integrator_steps = integrator_steps_;
    s.rhs_evaluations = rhs_.evaluations;
  }
  s.max_abs_error = metrics_.max_abs();
  s.rms_error = metrics_.rms();
  s.metric_samples = metrics_.count();
  s.final_state = x_;
  return s;
}

}  // namespace sgfpt
