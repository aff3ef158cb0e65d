// `sgfpt validate FILE [--show N] [--max-runs N] [--no-work-limit] [--max-output SIZE]`: a
// descriptor, a suite or an accuracy study, recognised by its top-level keys; the resolved form
// on stdout (one JSON document), the estimated work and output on stderr. Writes nothing.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command.hpp"
#include "max_output_option.hpp"
#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

struct ValidateOptions {
  std::string file;
  long show = 0;
  long max_runs = suite::kDefaultMaxRuns;
  bool no_work_limit = false;
  double max_output = io::kDefaultMaxOutput;  // as run and suite refuse
};

// Keys only one kind has (name and description are everyone's). suites.md and accuracy.md
// list them; the descriptor's come from its reader.
const std::vector<std::string> kSuiteKeys = {"experiments", "grid", "monte_carlo"};
const std::vector<std::string> kStudyKeys = {"experiment", "reference", "candidates", "modes"};
const std::vector<std::string> kTuneKeys = {"scenarios", "parameters", "objective", "optimizer"};
std::vector<std::string> descriptor_keys() {
  std::vector<std::string> keys = io::detail::descriptor_key_lists().front().second;
  std::erase_if(keys, [](const std::string& k) { return k == "name" || k == "description"; });
  return keys;
}

enum class InputKind { descriptor, suite, study, tune };

// The first kind whose own keys the object has: suite, then study, then descriptor (a file
// mixing them is read as the first, whose parser names the others' keys as unknown).
InputKind classify(const json& j, const fs::path& file) {
  if (!j.is_object())
    throw io::DescriptorError({{"", fmt::format("{}: expected a descriptor, a suite or an accuracy "
                                                "study (a JSON object), got {}",
                                                file.string(), io::detail::type_name(j))}});
  const auto has_any = [&](const std::vector<std::string>& keys) {
    return std::any_of(keys.begin(), keys.end(), [&](const std::string& k) { return j.contains(k); });
  };
  const std::vector<std::string> descriptor = descriptor_keys();
  if (has_any(kTuneKeys)) return InputKind::tune;  // before the suite's: its scenarios are one
  if (has_any(kSuiteKeys)) return InputKind::suite;
  if (has_any(kStudyKeys)) return InputKind::study;
  if (has_any(descriptor)) return InputKind::descriptor;
  std::vector<io::Issue> issues = {
      {"", fmt::format("{} is neither a descriptor, a suite nor an accuracy study: expected a "
                       "descriptor's keys ({}), a suite's ({}) or a study's ({})",
                       file.string(), fmt::join(descriptor, ", "), fmt::join(kSuiteKeys, ", "),
                       fmt::join(kStudyKeys, ", "))}};
  std::vector<std::string> known = descriptor;
  known.insert(known.end(), kSuiteKeys.begin(), kSuiteKeys.end());
  known.insert(known.end(), kStudyKeys.begin(), kStudyKeys.end());
  known.insert(known.end(), kTuneKeys.begin(), kTuneKeys.end());
  known.insert(known.end(), {"name", "description"});
  for (const auto& [key, value] : j.items()) {
    if (key == "name" || key == "description") continue;
    const std::string hint = io::did_you_mean(key, known);
    issues.push_back({"/" + io::detail::pointer_token(key),
                      "unknown key '" + key + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?")});
  }
  throw io::DescriptorError(std::move(issues));
}

// The estimates of many runs, summed (a suite's, a study's).
struct WorkTotal {
  long runs = 0, fixed_step_runs = 0;
  double cycles = 0, integrator_steps = 0, rhs_evaluations = 0, series_rows = 0;
  void add(const io::WorkEstimate& w) {
    ++runs;
    cycles += static_cast<double>(w.cycles);
    if (w.integrator_steps) {
      ++fixed_step_runs;
      integrator_steps += *w.integrator_steps;
      rhs_evaluations += w.rhs_evaluations.value_or(0.0);
    }
    series_rows += w.series_rows;
  }
  std::string work_line() const {
    std::string out = fmt::format("estimated work: {} control cycles in all", io::count(cycles));
    if (fixed_step_runs > 0)
      out += fmt::format("; {} fixed-step runs: {} integrator steps, {} rhs evaluations",
                         fixed_step_runs, io::count(integrator_steps), io::count(rhs_evaluations));
    if (runs > fixed_step_runs)
      out += fmt::format("; {} adaptive-step runs (their integrator steps and rhs evaluations "
                         "depend on the solution)",
                         runs - fixed_step_runs);
    return out + "\n";
  }
};

int validate_descriptor(const json& j, const fs::path& file, double max_output) {
  const ExperimentConfig c = io::parse_descriptor(j, file.parent_path());
  const io::WorkEstimate w = io::estimate_work(c);
  const io::OutputEstimate output = io::estimate_output(c, w);
  if (std::optional<io::Issue> i = io::output_limit_issue(c, output, max_output, "--max-output"))
    throw io::DescriptorError({std::move(*i)});  // as `sgfpt run` refuses it
  std::cout << io::to_json(c).dump(2) << "\n" << std::flush;
  io::print_quietly(stderr, io::describe_work(c, w, output));  // stdout stays JSON
  return kExitOk;
}

int validate_suite(const ValidateOptions& o) {
  // The validation `sgfpt suite` does before anything else (every generated descriptor parsed,
  // one at a time; more than max_runs runs refused), summing the estimates as it goes: each run
  // is parsed once, and none is kept; a signal stops the loading at the next run).
  WorkTotal total;
  suite::OutputCheck check(o.max_output, "--max-output");  // as `sgfpt suite` refuses it
  const suite::Suite s = suite::Suite::load(o.file, o.max_runs, check.visitor([&](long, const ExperimentConfig& c) {
    total.add(io::estimate_work(c));
  }));
  const suite::SuiteOutputEstimate output = check.finish(s);
  if (o.show > 0) {
    ordered_json doc = {{"suite", s.resolved()}, {"runs", ordered_json::array()}};
    for (long i = 0; i < std::min(o.show, s.size()); ++i) {
      io::throw_if_interrupted("validate stopped");
      doc["runs"].push_back({{"id", s.run_id(i)}, {"descriptor", ordered_json(io::to_json(s.config(i)))}});
    }
    std::cout << doc.dump(2) << "\n" << std::flush;
  } else {
    std::cout << s.resolved().dump(2) << "\n" << std::flush;  // suite.json, byte for byte
  }
  io::print_quietly(stderr, fmt::format("suite '{}': {} runs\n{}", s.name(), s.size(), total.work_line()));
  io::print_quietly(stderr, fmt::format("estimated output: {} series rows in all, {}\n", io::count(total.series_rows),
                                        suite::output_message(s, output)));
  return kExitOk;
}

// One run of a study, in run_study's order.
struct StudyRun {
  std::string what;  // as run_study's progress line names it
  accuracy::AccuracyMode mode;
  const IntegratorConfig* integrator;
};

int validate_study(const ValidateOptions& o) {
  const accuracy::AccuracyStudy study = accuracy::load_study(o.file);
  IntegratorConfig reference = study.reference, tight = study.reference;
  accuracy::rtol_of(tight) /= accuracy::kSelfConvergenceFactor;
  std::vector<StudyRun> runs = {{fmt::format("reference rtol {:g}", accuracy::rtol_of(reference)),
                                 accuracy::AccuracyMode::closed_loop, &study.reference}};
  for (accuracy::AccuracyMode m : study.modes)
    runs.push_back({fmt::format("reference rtol {:g}", accuracy::rtol_of(tight)), m, &tight});
  long candidate_runs = 0;
  for (const accuracy::AccuracyCandidate& c : study.candidates)
    for (std::size_t i = 0; i < c.settings.size(); ++i)
      for (accuracy::AccuracyMode m : study.modes) {
        runs.push_back({fmt::format("{} {} {:g}", c.label, c.fixed_step ? "step" : "rtol", c.settings[i]),
                        m, &c.runs[i]});
        ++candidate_runs;
      }
  // Each run is the experiment with that integrator, every cycle recorded (accuracy::simulate).
  const auto descriptor = [&](const StudyRun& r) {
    ExperimentConfig e = study.experiment;
    e.integrator = *r.integrator;
    e.output_every = 1;
    return e;
  };
  WorkTotal total;
  for (const StudyRun& r : runs) {
    io::throw_if_interrupted("validate stopped");
    total.add(io::estimate_work(descriptor(r)));
  }
  const json resolved = accuracy::to_json(study);
  if (o.show > 0) {
    ordered_json doc = {{"study", ordered_json(resolved)}, {"runs", ordered_json::array()}};
    for (std::size_t i = 0; i < std::min(static_cast<std::size_t>(o.show), runs.size()); ++i) {
      io::throw_if_interrupted("validate stopped");
      doc["runs"].push_back({{"run", runs[i].what},
                             {"mode", accuracy::to_string(runs[i].mode)},
                             {"descriptor", ordered_json(io::to_json(descriptor(runs[i])))}});
    }
    std::cout << doc.dump(2) << "\n" << std::flush;
  } else {
    std::cout << resolved.dump(2) << "\n" << std::flush;  // study.json, byte for byte
  }
  // A study writes no series: its tables (a row or so per run), study.json, reference.json
  // (about the size of study.json) and the work-precision figure (~100 kB).
  const double output_bytes = 2.0 * static_cast<double>(resolved.dump(2).size()) +
                              400.0 * static_cast<double>(runs.size()) + 100e3;
  io::print_quietly(stderr,
                    fmt::format("accuracy study '{}': {} runs (the reference, {} self-convergence, {} candidate "
                                "settings x {} modes)\n{}estimated output: about {} (tables, study.json, "
                                "reference.json, figure)\n",
                                study.name, runs.size(), study.modes.size(),
                                candidate_runs / static_cast<long>(std::max<std::size_t>(study.modes.size(), 1)),
                                study.modes.size(), total.work_line(), io::byte_size(output_bytes)));
  return kExitOk;
}

// A tune descriptor: its resolved form (DIR/tune.json) on stdout, the planned work on stderr:
// at most `evaluations` times every scenario.
int validate_tune(const ValidateOptions& o) {
  const tune::TuneSpec spec = tune::load_tune(o.file);
  WorkTotal per_evaluation;
  for (long i = 0; i < spec.scenarios.size(); ++i) {
    io::throw_if_interrupted("validate stopped");
    per_evaluation.add(io::estimate_work(spec.scenarios.config(i)));
  }
  std::cout << spec.document.dump(2) << "\n" << std::flush;
  io::print_quietly(stderr, fmt::format("tune '{}': {} parameters, {} scenarios, at most {} evaluations ({} runs)\n"
                                        "per evaluation, {}",
                                        spec.name, spec.parameters.size(), spec.scenarios.size(), spec.evaluations,
                                        io::count(static_cast<double>(spec.evaluations) * static_cast<double>(spec.scenarios.size())),
                                        per_evaluation.work_line()));
  return kExitOk;
}

int validate(const ValidateOptions& o) {
  io::set_work_limit(!o.no_work_limit);
  // Read once to decide (a regular file: the suite and study loaders read it again).
  const json j = io::read_json_file(o.file, "descriptor, suite or accuracy study");
  switch (classify(j, o.file)) {
    case InputKind::suite: return validate_suite(o);
    case InputKind::study: return validate_study(o);
    case InputKind::tune: return validate_tune(o);
    case InputKind::descriptor: break;
  }
  if (o.show > 0) {  // a descriptor generates no runs: say so rather than ignore the option
    io::print_quietly(stderr, fmt::format("error: --show N applies to suites and studies; {} is a descriptor\n", o.file));
    return kExitBadInput;
  }
  return validate_descriptor(j, o.file, o.max_output);
}

const Registrar validate_command{{.order = 20,
                              .name = "validate",
                              .description = "check a descriptor, suite, accuracy study or tune (recognised by its keys): the "
                  "resolved form on stdout, or its errors; the estimated work on stderr",
                              .configure = [](CLI::App& sub) -> std::function<int()> {
  auto o = std::make_shared<ValidateOptions>();
  sub.add_option("file", o->file, "descriptor, suite or accuracy study (JSON)")->required();
  sub.add_option("--show", o->show,
                  "suites and studies: stdout becomes {\"suite\"|\"study\": ..., \"runs\": [the "
                  "first N generated runs, resolved]}")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--max-runs", o->max_runs, "suites: refuse more runs than this (default 1e6)")
      ->check(CLI::Range(1L, suite::kMaxRunsCeiling));
  sub.add_flag("--no-work-limit", o->no_work_limit, kNoWorkLimitHelp);
  add_max_output_option(sub, o->max_output);
  return [o] { return validate(*o); };
}}};

}  // namespace
}  // namespace sgfpt::cli
