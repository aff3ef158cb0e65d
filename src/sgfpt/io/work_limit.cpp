#include <sgfpt/io/work_limit.hpp>

#include <atomic>
#include <cmath>

#include <fmt/format.h>

#include <optional>
#include <span>
#include <string_view>

#include <sgfpt/integrator_registry.hpp>
#include <sgfpt/io/enum_names.hpp>
#include <sgfpt/params.hpp>

namespace sgfpt::io {

namespace {
std::atomic<bool> g_work_limit{true};  // atomic: the Python package's calls may set it from any thread

// A registered integer parameter of the integrator (e.g. max_steps), if it has one.
class IntegerField final : public FieldVisitor {
 public:
  explicit IntegerField(std::string_view key) : key_(key) {}
  std::optional<long> value;
  void number(std::string_view, double&, const Range&) override {}
  void integer(std::string_view k, long& v, const Range&) override {
    if (k == key_) value = v;
  }
  void choice(std::string_view, std::size_t&, std::span<const std::string_view>,
              std::string_view) override {}
  void text(std::string_view, std::string&) override {}
  void invalid(std::string_view, std::string) override {}

 private:
  std::string_view key_;
};

std::optional<long> integer_field(AnyParams p, std::string_view key) {
  IntegerField f(key);
  p.fields(f);
  return f.value;
}

}  // namespace

std::string byte_size(double b) {
  if (b < 1e3) return fmt::format("{:.0f} B", b);
  if (b < 1e6) return fmt::format("{:.1f} kB", b / 1e3);
  if (b < 1e9) return fmt::format("{:.1f} MB", b / 1e6);
  if (b < 1e12) return fmt::format("{:.1f} GB", b / 1e9);
  return fmt::format("{:.3g} TB", b / 1e12);
}

std::string count(double x) {
  return x < 1e15 ? fmt::format("{:.0f}", x) : fmt::format("{:.3g}", x);
}

void set_work_limit(bool enabled) { g_work_limit.store(enabled); }
bool work_limit_enabled() { return g_work_limit.load(); }

WorkEstimate estimate_work(const ExperimentConfig& c) {
  WorkEstimate w;
  w.cycles = control_cycle_count(c.duration, c.controller.period);
  const IntegratorEntry* entry = find_integrator(c.integrator.kind);
  if (const std::optional<double> step = fixed_step(c.integrator); step && entry) {
    w.substeps = std::round(c.controller.period / *step);
    w.integrator_steps = static_cast<double>(w.cycles) * *w.substeps;
    w.rhs_evaluations = *w.integrator_steps * entry->rhs_per_step(c.integrator.params);
  }
  const long every = c.output_every > 0 ? c.output_every : 1;
  const double rows = static_cast<double>((w.cycles + every - 1) / every);
  switch (c.output_format) {
    case OutputFormat::csv:
      w.series_rows = rows + 1;
      w.series_bytes = w.series_rows * kSeriesBytesPerRow;
      break;
    case OutputFormat::npy:
      w.series_rows = rows;
      w.series_bytes = rows * kNpyBytesPerRow;
      break;
    case OutputFormat::none: break;
  }
  return w;
}

std::string describe_work(const ExperimentConfig& c, const WorkEstimate& w) {
  const std::string& kind = c.integrator.kind;
  std::string out = fmt::format("estimated work: {} control cycles", count(double(w.cycles)));
  if (w.integrator_steps) {
    out += fmt::format(" x {} substeps = {} integrator steps, {} rhs evaluations ({})",
                       count(*w.substeps), count(*w.integrator_steps), count(*w.rhs_evaluations),
                       kind);
  } else {
    out += fmt::format(" ({}: adaptive step; integrator steps and rhs evaluations depend on the "
                       "solution",
                       kind);
    if (const auto max_steps = integer_field(c.integrator.params, "max_steps"))
      out += fmt::format(", at most max_steps = {} steps per cycle", *max_steps);
    out += ")";
  }
  const std::string per = c.output_every == 1 ? std::string("control cycle")
                                               : fmt::format("{} control cycles", c.output_every);
  switch (c.output_format) {
    case OutputFormat::csv:
      out += fmt::format("\nestimated series.csv: {} rows (one per {}, plus the header), about {} at "
                         "an estimated {:.0f} bytes per row\n",
                         count(w.series_rows), per, byte_size(w.series_bytes), kSeriesBytesPerRow);
      break;
    case OutputFormat::npy:
      out += fmt::format("\nestimated series.npy: {} rows (one per {}), about {} at an estimated "
                         "{:.0f} bytes per row\n",
                         count(w.series_rows), per, byte_size(w.series_bytes), kNpyBytesPerRow);
      break;
    case OutputFormat::none: out += "\nno series file (output.format none)\n"; break;
  }
  return out;
}

}  // namespace sgfpt::io
