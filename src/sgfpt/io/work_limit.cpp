#include <sgfpt/io/work_limit.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sgfpt/integrators/erk_tables.hpp>
#include <sgfpt/io/enum_names.hpp>

namespace sgfpt::io {

namespace {
bool g_work_limit = true;  // written only before threads start (see set_work_limit)

// rhs evaluations per step of a fixed-step kind (ARKODE: the table's stages, an upper bound for
// a first-same-as-last table).
double evaluations_per_step(const IntegratorConfig& i) {
  switch (i.kind) {
    case IntegratorKind::euler:
    case IntegratorKind::semi_implicit_euler: return 1;
    case IntegratorKind::rk4: return 4;
    case IntegratorKind::arkode: return erk_table_info(i.table).stages;
    case IntegratorKind::cvode: break;
  }
  return 0;
}

std::string bytes(double b) {
  if (b < 1e3) return fmt::format("{:.0f} B", b);
  if (b < 1e6) return fmt::format("{:.1f} kB", b / 1e3);
  if (b < 1e9) return fmt::format("{:.1f} MB", b / 1e6);
  if (b < 1e12) return fmt::format("{:.1f} GB", b / 1e9);
  return fmt::format("{:.3g} TB", b / 1e12);
}
}  // namespace

std::string count(double x) {
  return x < 1e15 ? fmt::format("{:.0f}", x) : fmt::format("{:.3g}", x);
}

void set_work_limit(bool enabled) { g_work_limit = enabled; }
bool work_limit_enabled() { return g_work_limit; }

WorkEstimate estimate_work(const ExperimentConfig& c) {
  WorkEstimate w;
  w.cycles = control_cycle_count(c.duration, c.controller.period);
  if (is_fixed_step(c.integrator)) {
    w.substeps = std::round(c.controller.period / c.integrator.step);
    w.integrator_steps = static_cast<double>(w.cycles) * *w.substeps;
    w.rhs_evaluations = *w.integrator_steps * evaluations_per_step(c.integrator);
  }
  const long every = c.output_every > 0 ? c.output_every : 1;
  w.series_rows = static_cast<double>((w.cycles + every - 1) / every) + 1;
  w.series_bytes = w.series_rows * kSeriesBytesPerRow;
  return w;
}

std::string describe_work(const ExperimentConfig& c, const WorkEstimate& w) {
  const std::string kind(name_of(c.integrator.kind));
  std::string out = fmt::format("estimated work: {} control cycles", count(double(w.cycles)));
  if (w.integrator_steps) {
    out += fmt::format(" x {} substeps = {} integrator steps, {} rhs evaluations ({})",
                       count(*w.substeps), count(*w.integrator_steps), count(*w.rhs_evaluations),
                       kind);
  } else {
    out += fmt::format(" ({}: adaptive step; integrator steps and rhs evaluations depend on the "
                       "solution, at most max_steps = {} steps per cycle)",
                       kind, c.integrator.max_steps);
  }
  out += fmt::format("\nestimated series.csv: {} rows (one per {}, plus the header), about {} at "
                     "an estimated {:.0f} bytes per row\n",
                     count(w.series_rows),
                     c.output_every == 1 ? std::string("control cycle")
                                         : fmt::format("{} control cycles", c.output_every),
                     bytes(w.series_bytes), kSeriesBytesPerRow);
  return out;
}

}  // namespace sgfpt::io
