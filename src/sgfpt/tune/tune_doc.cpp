// The tune descriptor's reference (tune_doc.hpp). The names, bounds and defaults come from the
// reader's tables and the structs' defaults; only the meanings are written here.
#include <sgfpt/tune/tune_doc.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor_doc.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::tune {
namespace {

using nlohmann::json;

std::string code(std::string_view s) { return fmt::format("`{}`", s); }

std::string one_of(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + code(n);
  return "one of " + out;
}

// A default as the descriptor would write it: "max" quoted, 0 bare.
std::string value_text(const json& v) { return code(v.dump()); }

template <class E>
std::string name_text(const std::vector<std::string>& names, E e) {
  return value_text(json(names.at(static_cast<std::size_t>(e))));
}

struct Row {
  std::string pointer, type, default_value, allowed, meaning;
};

// The rows of a criterion (the objective, or a constraint at `at`).
void criterion_rows(std::vector<Row>& rows, const std::string& at, bool constraint) {
  const Criterion defaults{};
  rows.push_back({at + "/metric", "string", "required", one_of(suite::summary_metrics()),
                  constraint ? "as `/objective/metric`"
                             : "a per-joint metric of summary.json ([model.md §10, §16, §16.2](model.md#16-more-metrics)): "
                               "over the metrics window, or with `_run` over the whole run"});
  rows.push_back({at + "/joints", "string", name_text(joint_aggregate_names(), defaults.joints),
                  one_of(joint_aggregate_names()), "the aggregate of a run's value over its joints"});
  rows.push_back({at + "/scenarios", "string", name_text(scenario_aggregate_names(), defaults.scenarios),
                  one_of(scenario_aggregate_names()),
                  "the aggregate over the scenarios' values: `max` the worst case, `median` of type 7"});
  if (constraint)
    rows.push_back({at + "/at_most", "number", "required", "finite",
                    "the bound: an evaluation is feasible only when the aggregate is at most this"});
}

const std::vector<Row>& rows() {
  static const std::vector<Row> all = [] {
    const Parameter parameter{};
    const TuneSpec spec{};
    std::vector<Row> r = {
        {"/name", "string", "required", suite::kSuiteNameRule, "the tune's name"},
        {"/description", "string", value_text(json(spec.description)), "", "free text"},
        {"/scenarios", "string or object", "required",
         "a path relative to the tune file, or an inline suite ([suites.md](suites.md)), of at least one run",
         "the scenarios: each run of the suite is one; every list, grid and Monte Carlo feature applies"},
        {"/parameters/<pointer>", "object", "required (one or more)",
         "a JSON pointer holding a number or an array of numbers in every scenario's resolved descriptor (as "
         "`sgfpt validate` prints it); not one the scenarios vary, not inside another parameter's",
         "a tuned parameter; every entry of an array takes the value"},
        {"/parameters/<pointer>/low", "number", "required", "finite",
         "the lower bound; the bounds, the start and every value between them must be ones every scenario's "
         "descriptor accepts"},
        {"/parameters/<pointer>/high", "number", "required", "finite, > low, high − low a finite double",
         "the upper bound"},
        {"/parameters/<pointer>/scale", "string", name_text(scale_names(), parameter.scale),
         one_of(scale_names()) + "; `log` needs low > 0",
         "the optimizer's coordinates: u = (x − low)/(high − low), or the same in ln x"},
        {"/parameters/<pointer>/start", "number",
         "the first scenario's value when in [low, high], else the midpoint (geometric for `log`)", "in [low, high]",
         "where the local optimizers start (the grid's single point when it has one per parameter)"},
        {"/objective", "object", "required", "", "minimised: a metric aggregated over the joints, then the scenarios"},
    };
    criterion_rows(r, "/objective", false);
    r.push_back({"/constraints", "array of objects", "none", "",
                 "each as `/objective` with `at_most`; judge torque budgets on the `_run` metrics: an actuator sees "
                 "the start-up peak"});
    criterion_rows(r, "/constraints/<k>", true);
    r.push_back({"/optimizer", "object", "required", "", "the optimizer and its budget"});
    r.push_back({"/optimizer/kind", "string", "required", one_of(method_names()),
                 "the optimizer ([tuning.md](tuning.md#the-optimizers)): NLopt's local ones from `start`, the "
                 "global `crs2`, or a full factorial `grid`"});
    r.push_back({"/optimizer/evaluations", "integer", "required", fmt::format("a JSON integer in [1, {}]", kMaxEvaluations),
                 "the hard budget: at most this many evaluations, each a run of every scenario"});
    r.push_back({"/optimizer/seed", "integer", value_text(json(spec.seed)),
                 fmt::format("a JSON integer in [0, {}]", std::numeric_limits<decltype(spec.seed)>::max()),
                 "the seed of `crs2`'s generator (the other optimizers draw no random numbers)"});
    return r;
  }();
  return all;
}

std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

constexpr std::string_view kIntro = R"(## The tune descriptor

`sgfpt tune TUNE.json` ([tuning.md](tuning.md)) reads a descriptor of its own: the parameters of
a law at JSON pointers, chosen by one optimizer with one budget over a suite's runs (`sgfpt
validate` tells it by its `scenarios` key). The [rules](#rules) above hold for it too: unknown
keys, wrong types and values out of range are errors at their pointer, exit 2, nothing written.
Its checks against the scenarios are in [tuning.md](tuning.md#the-descriptor). `<pointer>`
stands for a key of `/parameters` (a JSON pointer into every scenario's resolved descriptor, such
as `/kinematics/lambda`), `<k>` for a constraint's index.

| pointer | type | default | allowed | meaning |
|---|---|---|---|---|
)";

}  // namespace

std::string tune_reference() {
  std::string out(kIntro);
  for (const Row& r : rows())
    out += fmt::format("| {} | {} | {} | {} | {} |\n", code(r.pointer), escape_cell(r.type),
                       escape_cell(r.default_value), escape_cell(r.allowed), escape_cell(r.meaning));
  return out;
}

std::string schema_reference() { return io::descriptor_reference() + "\n" + tune_reference(); }

std::vector<std::string> undocumented_tune_keys() {
  std::vector<std::string> out;
  std::set<std::string> described;
  for (const Row& r : rows()) described.insert(r.pointer);
  std::set<std::pair<std::string, std::string>> accepted;  // (object, key)
  std::set<std::string> objects;
  for (const auto& [object, keys] : tune_key_lists()) {
    objects.insert(object);
    for (const std::string& key : keys) {
      accepted.emplace(object, key);
      const std::string pointer = object + "/" + key;
      const bool found = std::any_of(described.begin(), described.end(), [&](const std::string& p) {
        return p == pointer || p.starts_with(pointer + "/");
      });
      if (!found) out.push_back(pointer + ": accepted by the reader but not described");
    }
  }
  for (const std::string& p : described) {
    const std::size_t slash = p.rfind('/');
    if (!objects.contains(p) && !accepted.contains({p.substr(0, slash), p.substr(slash + 1)}))
      out.push_back(p + ": described but not a key the reader accepts");
  }
  return out;
}

}  // namespace sgfpt::tune
