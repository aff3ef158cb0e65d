// The files of an accuracy study (accuracy.hpp): accuracy.csv, orders.csv, failures.csv,
// reference.json and study.json, staged and renamed into place; the work-precision figure
// is drawn into the staged directory by the caller's StudyFigures (accuracy.hpp).
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/run_writer.hpp>

namespace sgfpt::accuracy {
using namespace sgfpt::io;  // the layer below
using io::to_json;  // beside this layer's own to_json
using io::to_string;  // beside this layer's own to_string
namespace {

using io::detail::number_text;
using nlohmann::json;

std::string field(const std::optional<double>& x) { return x ? number_text(*x) : ""; }

json cost(const RunSummary& s) {
  return {{"status", to_string(s.status)}, {"message", s.message},
          {"steps", s.integrator_steps},   {"rhs_evaluations", s.rhs_evaluations},
          {"wall_time_s", s.wall_time_s}};
}

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

}  // namespace

void drop_timings(AccuracyResult& r) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  r.wall_time_s = r.reference.wall_time_s = none;
  for (SelfConvergence& sc : r.self_convergence) sc.tight.wall_time_s = none;
  for (AccuracyRow& row : r.rows) row.summary.wall_time_s = none;
}

std::string accuracy_csv(const AccuracyResult& r) {
  std::string out = std::string(kAccuracyHeader) + "\n";
  for (const AccuracyRow& row : r.rows) {
    const auto& e = row.error;
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", row.label, number_text(row.setting),
                       to_string(row.mode), field(e ? std::optional(e->max) : std::nullopt),
                       field(e ? std::optional(e->rms) : std::nullopt),
                       field(e ? std::optional(e->final) : std::nullopt),
                       row.summary.rhs_evaluations, row.summary.integrator_steps,
                       std::isnan(row.summary.wall_time_s) ? "" : number_text(row.summary.wall_time_s));
  }
  return out;
}

std::string orders_csv(const AccuracyResult& r) {
  std::string out = std::string(kOrdersHeader) + "\n";
  for (const OrderFit& f : r.orders)
    out += fmt::format("{},{},{}\n", f.label, to_string(f.mode), field(f.order));
  return out;
}

std::string failures_csv(const AccuracyResult& r) {
  std::string out = std::string(kFailuresHeader) + "\n";
  for (const AccuracyRow& row : r.rows) {
    if (row.summary.status == RunStatus::ok && row.error) continue;
    std::string message = row.summary.status == RunStatus::ok
                              ? "no comparable trajectory" : row.summary.message;
    std::string quoted = "\"";
    for (char ch : message) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    out += fmt::format("{},{},{},{},{},{}\"\n", row.label, number_text(row.setting),
                       to_string(row.mode), to_string(row.summary.status),
                       number_text(row.summary.t_end), quoted);
  }
  return out;
}

std::vector<std::string> reference_warnings(const AccuracyResult& r) {
  std::vector<std::string> out;
  for (const SelfConvergence& sc : r.self_convergence) {
    const char* mode = to_string(sc.mode);
    if (!sc.max_difference) {
      out.push_back(fmt::format("the tightened reference failed in {} ({}: {}); the reference "
                                "is not checked in this mode", mode, to_string(sc.tight.status),
                                sc.tight.message));
    } else if (!sc.below_reported_errors()) {
      out.push_back(fmt::format(
          "in {} the reference's self-convergence {:.3e} rad is not below the smallest reported "
          "error_max {:.3e} rad: errors below ~{:.1e} rad are not resolved in this mode{}",
          mode, *sc.max_difference, sc.smallest_error.value_or(NAN), *sc.max_difference,
          sc.mode == AccuracyMode::closed_loop
              ? " (a discontinuous controller, e.g. the forgetting-buffer tuner's sign test, "
                "amplifies tiny differences; open loop measures the integration error alone)"
              : ""));
    }
  }
  return out;
}

json reference_json(const AccuracyStudy& s, const AccuracyResult& r) {
  ExperimentConfig e = s.experiment;
  e.integrator = s.reference;
  json checks = json::array();
  bool all_ok = true;
  for (const SelfConvergence& sc : r.self_convergence) {
    const bool ok = sc.below_reported_errors();
    all_ok = all_ok && ok;
    checks.push_back({
        {"mode", to_string(sc.mode)},
        {"tightened", {{"rtol", rtol_of(e.integrator) / kSelfConvergenceFactor},
                       {"atol", atol_of(e.integrator)}}},
        {"max_difference", optional_number(sc.max_difference)},
        {"resolution_floor",
         optional_number(sc.max_difference
                             ? std::optional(kResolutionFactor * *sc.max_difference)
                             : std::nullopt)},
        {"smallest_reported_error_max", optional_number(sc.smallest_error)},
        {"below_reported_errors", ok},
        {"tightened_cost", cost(sc.tight)},
    });
  }
  return {
      {"integrator", to_json(e)["integrator"]},
      {"cost", cost(r.reference)},
      {"control_steps", r.reference.control_steps},
      {"t_end", r.reference.t_end},
      {"final_state", r.reference.final_state},
      {"self_convergence", checks},
      {"self_convergence_ok", all_ok},
      {"warnings", reference_warnings(r)},
      {"definition",
       "self-convergence: max over the control instants of ||q_tight - q_ref||_inf, q_tight "
       "from the reference with rtol divided by 100 (open loop: under the reference's "
       "recorded Q_k). It must be below every reported error_max; errors below "
       "resolution_floor (10x it) are left out of the order fits"},
      {"study_wall_time_s", r.wall_time_s},
      {"provenance", provenance()},
  };
}

std::string write_study(const AccuracyStudy& s, const AccuracyResult& r,
                        const std::filesystem::path& out, bool force, const StudyFigures& figures) {
  StagedDirectory dir(out, OutputKind::accuracy, force);
  const auto& d = dir.path();
  write_file_atomically(d / "accuracy.csv", accuracy_csv(r));
  write_file_atomically(d / "orders.csv", orders_csv(r));
  write_file_atomically(d / "failures.csv", failures_csv(r));
  write_file_atomically(d / "reference.json", reference_json(s, r).dump(2) + "\n");
  write_file_atomically(d / "study.json", to_json(s).dump(2) + "\n");
  // The message names the files where they will be, not the staging directory that is renamed.
  const std::string figure_problem = dir.as_final(figures ? figures(d) : std::string());
  dir.commit();
  return figure_problem;
}

}  // namespace sgfpt::accuracy
