#include <sgfpt/simulation.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <sgfpt/registry.hpp>
#include <sgfpt/simulation_impl.hpp>

namespace sgfpt {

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

std::vector<std::string> simulation_detail::series_header(int n, const LawColumns& law) {
  std::vector<std::string> h{"t"};
  const auto add = [&](std::string_view pattern) {
    for (std::string& s : joint_columns(pattern, n)) h.push_back(std::move(s));
  };
  add("q{}");
  add("dq{}");
  add("q{}_nom");
  h.insert(h.end(), law.before.begin(), law.before.end());
  add("ddq{}_real");
  add("Q{}");
  h.insert(h.end(), law.after.begin(), law.after.end());
  return h;
}

Simulation::Simulation(const ExperimentConfig& config) {
  const PlantEntry* plant = find_plant(config.plant.kind);
  if (!plant) throw std::invalid_argument("unknown plant '" + config.plant.kind + "'");
  impl_ = plant->simulate(config);
}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

RunSummary Simulation::run(RowSink* sink, const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  impl_->run_loop(sink, stop);
  RunSummary s = summary();
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace sgfpt
