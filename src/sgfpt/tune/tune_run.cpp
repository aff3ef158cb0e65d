// Evaluating a tune's scenarios and driving the optimizers (tune.hpp, docs/tuning.md).
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlopt.hpp>
#include <omp.h>

#include <sgfpt/batch/batch.hpp>
#include <sgfpt/io/csv.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/output_marker.hpp>
#include <sgfpt/metrics.hpp>
#include <sgfpt/simulation.hpp>
#include <sgfpt/stats/stats.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::tune {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// What a local optimizer is handed for an infeasible point: +inf breaks BOBYQA's and COBYLA's
// quadratic and linear models, so a finite value far above any metric (docs/tuning.md).
constexpr double kPenalty = 1e30;

// A metric of a run's summary per joint: the window's or, with the suffix, the whole run's.
std::vector<double> metric_of(const RunSummary& s, const std::string& name) {
  const std::string_view suffix = kWholeRunSuffix;
  const bool whole = name.ends_with(suffix);
  const std::string base = whole ? name.substr(0, name.size() - suffix.size()) : name;
  const MetricValues& m = whole ? s.whole_run : static_cast<const MetricValues&>(s);
  if (m.metric_samples == 0) return {};
  for (const auto& [key, member] : kMetricFields)
    if (base == key) return m.*member;
  throw std::logic_error("unknown metric " + name);
}

double over_joints(const std::vector<double>& v, JointAggregate a) {
  if (v.empty()) return kNaN;
  double x = a == JointAggregate::max ? -kInf : 0.0;
  for (double e : v) x = a == JointAggregate::max ? std::max(x, e) : x + e;
  return a == JointAggregate::mean ? x / static_cast<double>(v.size()) : x;
}

// Over the scenarios that ran ok (in scenario order); NaN when none did, or one has no value.
double over_scenarios(const std::vector<double>& v, ScenarioAggregate a) {
  if (v.empty()) return kNaN;
  for (double x : v)
    if (std::isnan(x)) return kNaN;
  switch (a) {
    case ScenarioAggregate::max: return *std::max_element(v.begin(), v.end());
    case ScenarioAggregate::mean: {
      double s = 0;
      for (double x : v) s += x;
      return s / static_cast<double>(v.size());
    }
    case ScenarioAggregate::median: {
      std::vector<double> sorted = v;
      std::sort(sorted.begin(), sorted.end());
      return stats::quantile_sorted(sorted, 0.5);
    }
  }
  return kNaN;
}

std::string cell(double x) { return std::isnan(x) ? std::string() : fmt::format("{}", x); }

}  // namespace

double to_scaled(const Parameter& p, double x) {
  if (p.scale == Scale::log) return (std::log(x) - std::log(p.low)) / (std::log(p.high) - std::log(p.low));
  return (x - p.low) / (p.high - p.low);
}

double from_scaled(const Parameter& p, double u) {
  if (u <= 0.0) return p.low;
  if (u >= 1.0) return p.high;
  if (u == to_scaled(p, p.start)) return p.start;  // the start as given, not its round trip
  if (p.scale == Scale::log) return std::clamp(std::exp(std::log(p.low) + u * (std::log(p.high) - std::log(p.low))), p.low, p.high);
  return std::clamp(p.low + u * (p.high - p.low), p.low, p.high);
}

json apply(const TuneSpec& spec, std::size_t i, const std::vector<double>& values) {
  json d = spec.resolved.at(i);
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    json& v = d.at(json::json_pointer(spec.parameters[k].pointer));
    if (v.is_array())
      for (json& e : v) e = values[k];
    else
      v = values[k];
  }
  return d;
}

namespace {

// Scenario i's configuration with the values applied: a value inside the range that the
// descriptor refuses is the tune's error, at /parameters.
ExperimentConfig scenario_config(const TuneSpec& spec, std::size_t i, const std::vector<double>& values) {
  try {
    return io::parse_descriptor(apply(spec, i, values));
  } catch (const io::DescriptorError& e) {
    throw io::DescriptorError({{"/parameters", fmt::format("the values ({}) make scenario {} invalid: {}",
                                                           fmt::join(values, ", "), spec.scenarios.run_id(static_cast<long>(i)),
                                                           io::to_string(e.issues().front()))}});
  }
}

// Work items 0 … count-1 on `jobs` threads; the first exception is rethrown after all stopped.
template <class Work>
void parallel_items(long count, int jobs, const std::atomic<bool>* stop, const Work& work) {
  std::exception_ptr error;
  std::atomic<bool> failed_hard{false};
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, jobs))
  for (long w = 0; w < count; ++w) {
    if (failed_hard.load() || (stop && stop->load(std::memory_order_relaxed))) continue;
    try {
      work(w);
    } catch (...) {
#pragma omp critical(sgfpt_tune_error)
      if (!error) error = std::current_exception();
      failed_hard = true;
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace

Evaluation evaluate(const TuneSpec& spec, const std::vector<double>& values, int jobs, const std::atomic<bool>* stop,
                    suite::Engine engine, const ScenarioSpread* spread) {
  const std::size_t n = spec.resolved.size();
  // Every scenario's configuration, on every process (a value the descriptor refuses is then
  // the same error everywhere).
  std::vector<ExperimentConfig> configs;
  configs.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (stop && stop->load(std::memory_order_relaxed)) break;  // said below, after the others agree
    configs.push_back(scenario_config(spec, i, values));
  }
  const bool prepared = configs.size() == n;  // else stopped: nothing is planned or run
  // The work items: one per scenario, or as `sgfpt suite --engine batch` plans them over all
  // the scenarios in their order (so the lanes, and the digits, depend on neither the threads
  // nor the processes); item w is run by process w mod size.
  std::vector<std::vector<std::size_t>> items;
  std::vector<char> lanes;  // per item: a batch
  const batch::Target* target = nullptr;
  if (prepared && engine == suite::Engine::batch) {
    target = &batch::best_target();
    const suite::BatchPlan plan = suite::plan_batches(
        static_cast<long>(n), [&](long i) { return configs[static_cast<std::size_t>(i)]; }, target->lanes,
        [](long) { return true; });
    for (const auto& [is_batch, at] : plan.order) {
      std::vector<std::size_t> item;
      if (is_batch) for (const long i : plan.batches[at]) item.push_back(static_cast<std::size_t>(i));
      else item.push_back(static_cast<std::size_t>(plan.scalar[at]));
      items.push_back(std::move(item));
      lanes.push_back(is_batch ? 1 : 0);
    }
  } else if (prepared) {
    for (std::size_t i = 0; i < n; ++i) items.push_back({i});
    lanes.assign(n, 0);
  }
  const int rank = spread ? spread->rank() : 0, size = spread ? spread->size() : 1;
  std::vector<std::size_t> mine;
  std::vector<int> owner(n, 0);
  for (std::size_t w = 0; w < items.size(); ++w) {
    const int o = static_cast<int>(w % static_cast<std::size_t>(size));
    for (const std::size_t i : items[w]) owner[i] = o;
    if (o == rank) mine.push_back(w);
  }

  // A scenario's row: whether its run ended ok, then the objective's and each constraint's
  // value over its joints — all an evaluation needs of it.
  const std::size_t width = 2 + spec.constraints.size();
  std::vector<double> rows(n * width, 0.0);
  const auto record = [&](std::size_t i, const RunSummary& s) {
    double* row = &rows[i * width];
    row[0] = s.status == RunStatus::ok ? 1.0 : 0.0;
    if (s.status != RunStatus::ok) return;
    row[1] = over_joints(metric_of(s, spec.objective.metric), spec.objective.joints);
    for (std::size_t k = 0; k < spec.constraints.size(); ++k)
      row[2 + k] = over_joints(metric_of(s, spec.constraints[k].metric), spec.constraints[k].joints);
  };
  int status = 0;  // 0 ran, 128 + signal stopped, 1 failed
  std::exception_ptr failure;
  try {
    parallel_items(static_cast<long>(mine.size()), jobs, stop, [&](long m) {
      const std::size_t w = mine[static_cast<std::size_t>(m)];
      if (!lanes[w]) {
        const std::size_t i = items[w].front();
        record(i, Simulation(configs[i]).run(nullptr, stop));
        return;
      }
      std::vector<const ExperimentConfig*> batch;
      for (const std::size_t i : items[w]) batch.push_back(&configs[i]);
      const std::vector<RunSummary> done = batch::run(*target, batch, {}, stop);  // no series: no sinks
      for (std::size_t l = 0; l < done.size(); ++l) record(items[w][l], done[l]);
    });
    if (stop && stop->load()) io::throw_if_interrupted("while the scenarios ran");
  } catch (const io::Interrupted& e) {
    status = 128 + e.signal();
    failure = std::current_exception();
  } catch (...) {
    status = 1;
    failure = std::current_exception();
  }
  if (spread) {
    const int worst = spread->exchange(rows, width, owner, status);
    if (worst != 0 && !failure) {
      if (worst >= 128) throw io::Interrupted(worst - 128, "the scenarios stopped on another process");
      throw std::runtime_error("a scenario's run failed on another process");
    }
  }
  if (failure) std::rethrow_exception(failure);

  Evaluation e;
  e.values = values;
  const auto aggregate = [&](std::size_t column, ScenarioAggregate how) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
      if (rows[i * width] == 1.0) v.push_back(rows[i * width + column]);
    return over_scenarios(v, how);
  };
  for (std::size_t i = 0; i < n; ++i) e.n_failed += rows[i * width] == 1.0 ? 0 : 1;
  const double objective = aggregate(1, spec.objective.scenarios);
  e.feasible = e.n_failed == 0 && !std::isnan(objective);
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    e.constraints.push_back(aggregate(2 + k, spec.constraints[k].scenarios));
    e.feasible = e.feasible && e.constraints.back() <= spec.constraints[k].at_most;  // NaN: not held
  }
  e.objective = e.feasible ? objective : kInf;
  if (e.n_failed == 0) e.unconstrained = objective;
  return e;
}

SpreadFactory& mpi_spread() {
  static SpreadFactory factory = nullptr;
  return factory;
}

TuneResult run_tune(const TuneSpec& spec, int jobs, const std::vector<Evaluation>& known,
                    const std::function<void(long, const Evaluation&)>& on_evaluation, const std::atomic<bool>* stop,
                    suite::Engine engine, const ScenarioSpread* spread) {
  TuneResult r;
  const std::size_t n = spec.parameters.size();
  // Evaluation of the point u (scaled): a kept one when resuming (the optimizer asks for the same
  // points again: checked), else the scenarios run.
  const auto evaluate_at = [&](const std::vector<double>& u) -> const Evaluation& {
    std::vector<double> values(n);
    for (std::size_t k = 0; k < n; ++k) values[k] = from_scaled(spec.parameters[k], u[k]);
    const long index = static_cast<long>(r.history.size());
    if (r.history.size() < known.size()) {
      const Evaluation& kept = known[r.history.size()];
      if (kept.values != values)
        throw io::OutputRefused(fmt::format("history.csv's evaluation {} has other values than the optimizer asks for "
                                            "now: it is not this tune's (or it was edited, or made on the other --engine)", index + 1));
      // COBYLA is handed the objective of a point that broke only a constraint, which
      // history.csv does not keep (its objective is inf): that evaluation is made again.
      if (spec.method == Method::cobyla && !kept.feasible && kept.n_failed == 0)
        r.history.push_back(evaluate(spec, values, jobs, stop, engine, spread));
      else
        r.history.push_back(kept);
    } else {
      r.history.push_back(evaluate(spec, values, jobs, stop, engine, spread));
      if (on_evaluation) on_evaluation(index, r.history.back());
    }
    return r.history.back();
  };

  if (spec.method == Method::grid) {
    // m points per parameter, m the largest with m^p <= evaluations; the last parameter fastest.
    long m = 1;
    const auto fits = [&](long mm) {
      long double t = 1;
      for (std::size_t k = 0; k < n; ++k) t *= static_cast<long double>(mm);
      return t <= static_cast<long double>(spec.evaluations);
    };
    while (fits(m + 1)) ++m;
    long total = 1;
    for (std::size_t k = 0; k < n; ++k) total *= m;
    std::vector<double> u(n);
    for (long idx = 0; idx < total; ++idx) {
      long rest = idx;
      for (std::size_t k = n; k-- > 0;) {
        const long digit = rest % m;
        rest /= m;
        u[k] = m == 1 ? to_scaled(spec.parameters[k], spec.parameters[k].start) : double(digit) / double(m - 1);
      }
      (void)evaluate_at(u);
    }
  } else {
    nlopt::algorithm a = nlopt::LN_BOBYQA;
    switch (spec.method) {
      case Method::nelder_mead: a = nlopt::LN_NELDERMEAD; break;
      case Method::sbplx: a = nlopt::LN_SBPLX; break;
      case Method::bobyqa: a = nlopt::LN_BOBYQA; break;
      case Method::cobyla: a = nlopt::LN_COBYLA; break;
      case Method::crs2: a = nlopt::GN_CRS2_LM; break;
      case Method::grid: break;
    }
    nlopt::opt opt(a, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(static_cast<int>(spec.evaluations));
    opt.set_xtol_rel(1e-8);
    if (spec.method == Method::crs2) nlopt::srand(spec.seed);  // its only randomness
    const bool native = spec.method == Method::cobyla;
    struct Context {
      const std::function<const Evaluation&(const std::vector<double>&)>* evaluate;
      const TuneSpec* spec;
      const TuneResult* result;
      bool native;
      std::size_t constraint;
      std::exception_ptr error;
    };
    const std::function<const Evaluation&(const std::vector<double>&)> eval = evaluate_at;
    Context ctx{&eval, &spec, &r, native, 0, nullptr};
    // A C callback must not throw through NLopt's C code: the exception is kept and the
    // optimization forced to stop.
    const auto objective = [](unsigned dim, const double* x, double*, void* data) -> double {
      auto* c = static_cast<Context*>(data);
      // The budget is hard: CRS2 goes past NLopt's maxeval by a few.
      if (static_cast<long>(c->result->history.size()) >= c->spec->evaluations) throw nlopt::forced_stop();
      try {
        const Evaluation& e = (*c->evaluate)(std::vector<double>(x, x + dim));
        if (e.feasible) return e.objective;
        // COBYLA sees the violations itself: the objective as if they held.
        if (c->native && !std::isnan(e.unconstrained)) return e.unconstrained;
        return kPenalty;
      } catch (...) {
        c->error = std::current_exception();
        throw nlopt::forced_stop();
      }
    };
    std::vector<std::unique_ptr<Context>> constraint_ctx;
    if (native)
      for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
        constraint_ctx.push_back(std::make_unique<Context>(ctx));
        constraint_ctx.back()->constraint = k;
        opt.add_inequality_constraint(
            [](unsigned dim, const double* x, double*, void* data) -> double {
              auto* c = static_cast<Context*>(data);
              // The point's evaluation is the last one made: NLopt evaluates the objective first.
              const Evaluation& e = c->result->history.back();
              (void)dim, (void)x;
              const double v = e.constraints[c->constraint];
              return std::isnan(v) || e.n_failed > 0 ? kPenalty : v - c->spec->constraints[c->constraint].at_most;
            },
            constraint_ctx.back().get(), 0.0);
      }
    opt.set_min_objective(objective, &ctx);
    std::vector<double> u(n);
    for (std::size_t k = 0; k < n; ++k) u[k] = to_scaled(spec.parameters[k], spec.parameters[k].start);
    double f = 0;
    try {
      (void)opt.optimize(u, f);
    } catch (const nlopt::forced_stop&) {
      if (ctx.error) std::rethrow_exception(ctx.error);
    } catch (const nlopt::roundoff_limited&) {
      // the optimizer's own end: what it has is the result
    }
    if (ctx.error) std::rethrow_exception(ctx.error);
  }

  if (r.history.size() < known.size())
    throw io::OutputRefused(fmt::format("history.csv holds {} evaluations, and this tune ends after {}: it is not "
                                        "this tune's (or rows were added)", known.size(), r.history.size()));
  for (std::size_t i = 0; i < r.history.size(); ++i)
    if (r.history[i].feasible && (r.best < 0 || r.history[i].objective < r.history[static_cast<std::size_t>(r.best)].objective))
      r.best = static_cast<long>(i);
  if (r.best >= 0)
    for (std::size_t k = 0; k < n; ++k) {
      const double u = to_scaled(spec.parameters[k], r.history[static_cast<std::size_t>(r.best)].values[k]);
      if (u <= 0.01 + 1e-12 || u >= 0.99 - 1e-12) r.at_bound.push_back(spec.parameters[k].pointer);  // u's rounding: both ends alike
    }
  return r;
}

std::string history_header(const TuneSpec& spec) {
  std::string h = "evaluation";
  for (const Parameter& p : spec.parameters) (h += ',') += io::csv_field(p.pointer);  // not "," + s: GCC 12's false -Wrestrict
  h += ",objective";
  for (std::size_t k = 0; k < spec.constraints.size(); ++k)
    h += fmt::format(",constraint_{}_{}", k + 1, spec.constraints[k].metric);
  return h + ",n_failed,feasible\n";
}

std::string history_row(const TuneSpec& spec, long index, const Evaluation& e) {
  std::string row = std::to_string(index + 1);
  for (double v : e.values) row += fmt::format(",{}", v);
  row += fmt::format(",{}", e.objective);
  for (double c : e.constraints) (row += ',') += cell(c);
  (void)spec;
  return row + fmt::format(",{},{}\n", e.n_failed, e.feasible ? "true" : "false");
}

std::vector<Evaluation> read_history(const TuneSpec& spec, const fs::path& file) {
  const std::optional<std::string> text = io::read_regular_file(file, std::uintmax_t{1} << 32);
  if (!text) throw io::OutputRefused(fmt::format("{} is not a regular file sgfpt can read", file.string()));
  // A killed tune may have left half a row: it is dropped (and evaluated again).
  std::istringstream in(text->substr(0, text->rfind('\n') == std::string::npos ? 0 : text->rfind('\n') + 1));
  std::string line;
  const std::string header = history_header(spec);
  if (!std::getline(in, line) || line + "\n" != header)
    throw io::OutputRefused(fmt::format("{}: its header is not this tune's ({})", file.string(), header.substr(0, header.size() - 1)));
  std::vector<Evaluation> out;
  const std::size_t p = spec.parameters.size(), c = spec.constraints.size();
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f(1);
    for (char ch : line)
      if (ch == ',') f.emplace_back();
      else f.back().push_back(ch);
    const auto bad = [&] {
      return io::OutputRefused(fmt::format("{}: row {} is not an evaluation of this tune: {}", file.string(), out.size() + 1, line));
    };
    if (f.size() != 1 + p + 1 + c + 2 || f[0] != std::to_string(out.size() + 1)) throw bad();
    const auto num = [&](const std::string& s) {
      if (s.empty()) return kNaN;
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(s, &used);
      } catch (const std::exception&) {
        throw bad();
      }
      if (used != s.size()) throw bad();
      return x;
    };
    Evaluation e;
    for (std::size_t k = 0; k < p; ++k) e.values.push_back(num(f[1 + k]));
    e.objective = num(f[1 + p]);
    for (std::size_t k = 0; k < c; ++k) e.constraints.push_back(num(f[2 + p + k]));
    e.n_failed = static_cast<long>(num(f[2 + p + c]));
    if (f[3 + p + c] != "true" && f[3 + p + c] != "false") throw bad();
    e.feasible = f[3 + p + c] == "true";
    out.push_back(std::move(e));
  }
  return out;
}

ordered_json best_json(const TuneSpec& spec, const TuneResult& r) {
  ordered_json b;
  ordered_json params = ordered_json::object();
  const Evaluation* e = r.best >= 0 ? &r.history[static_cast<std::size_t>(r.best)] : nullptr;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k)
    params[spec.parameters[k].pointer] = e ? ordered_json(e->values[k]) : ordered_json(nullptr);
  b["parameters"] = params;
  b["objective"] = e ? ordered_json(e->objective) : ordered_json(nullptr);
  b["evaluations"] = r.history.size();
  b["feasible"] = e != nullptr;
  b["at_bound"] = r.at_bound;
  return b;
}

ordered_json tuned_suite(const TuneSpec& spec, const std::vector<double>& values) {
  ordered_json s = spec.scenarios.resolved();
  // The shape each pointer has in the scenarios (a number or an array of n).
  const auto write = [&](ordered_json& d) {
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const json::json_pointer p(spec.parameters[k].pointer);
      const json& shape = spec.resolved.front().at(p);
      ordered_json v = values[k];
      if (shape.is_array()) v = ordered_json(std::vector<double>(shape.size(), values[k]));
      d[ordered_json::json_pointer(spec.parameters[k].pointer)] = v;
    }
  };
  if (s.contains("experiments"))
    for (ordered_json& d : s["experiments"]) write(d);
  for (const char* kind : {"grid", "monte_carlo"})
    if (s.contains(kind))
      for (ordered_json& b : s[kind]) write(b["base"]);
  return s;
}

}  // namespace sgfpt::tune
