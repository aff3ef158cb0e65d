// A tune's directory (tune.hpp's tune_into, docs/tuning.md "Outputs"): what `sgfpt tune` and
// the Python sgfpt.tune both write, so that the two cannot differ.
#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include <sgfpt/batch/batch.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/manifest.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::tune {
namespace {
namespace fs = std::filesystem;
constexpr const char* kHistory = "history.csv";
constexpr const char* kEngine = "engine.json";

// engine.json: what made the history's digits (the batch engine's are its SIMD target's), which a
// resume must use again: the kept rows are replayed as written, so another engine would go on
// from them with other digits unseen.
nlohmann::ordered_json engine_json(suite::Engine engine) {
  if (engine == suite::Engine::scalar) return {{"engine", "scalar"}};
  const batch::Target& t = batch::best_target();
  return {{"engine", "batch"}, {"target", t.name}, {"lanes", t.lanes}};
}
}  // namespace

TuneResult tune_into(const TuneSpec& spec, const TuneOutput& o, const TuneProgress& progress,
                     const std::atomic<bool>* stop) {
  std::vector<fs::path> inputs = spec.scenarios.input_files();
  inputs.insert(inputs.end(), o.inputs.begin(), o.inputs.end());
  // Never more threads than scenarios (OpenMP would start them all: -j 200000 ran out of memory).
  const int jobs = static_cast<int>(std::min<long>(suite::resolve_jobs(o.jobs), spec.scenarios.size()));

  // DIR: new (created and marked here), or with force a staged replacement that a complete
  // tune swaps in (a stopped one leaves the old), or with resume the interrupted one itself.
  fs::path dir;
  std::optional<io::StagedDirectory> staged;
  io::DirectoryLock lock, old_lock;
  std::vector<Evaluation> known;
  const std::string shown = o.out.string();
  if (o.resume) {
    dir = io::real_output_path(o.out);
    if (io::marker_kind(dir) != std::optional<std::string>("tune"))
      throw io::OutputRefused(fmt::format("{} is not a tune directory written by sgfpt: nothing to resume", shown));
    lock = io::DirectoryLock(dir);
    io::require_only_sgfpt_files(dir, "--resume");
    const std::optional<std::string> kept = io::read_regular_file(dir / "tune.json", std::uintmax_t{1} << 30);
    if (!kept || nlohmann::ordered_json::parse(*kept, nullptr, false) != spec.document)
      throw io::OutputRefused(fmt::format("{}/tune.json is not this tune's descriptor: --resume continues the same tune only", shown));
    // A directory from before engine.json: the scalar engine's.
    const std::optional<std::string> made = io::read_regular_file(dir / kEngine, std::uintmax_t{1} << 20);
    const nlohmann::ordered_json was = made ? nlohmann::ordered_json::parse(*made, nullptr, false) : engine_json(suite::Engine::scalar);
    const nlohmann::ordered_json now = engine_json(o.engine);
    if (was != now)
      throw io::OutputRefused(fmt::format("{} was tuned on {}, this resume would go on on {}: resume it with the engine (and "
                                          "SIMD target) it began on", shown, io::printable(was.dump()), io::printable(now.dump())));
    known = read_history(spec, dir / kHistory);
  } else {
    const io::OutputTarget target = io::check_output(o.out, io::OutputKind::tune, o.force, inputs);
    if (target.exists) {
      old_lock = io::DirectoryLock(target.resolved);  // force: nobody is running the old one
      staged.emplace(target.resolved, io::OutputKind::tune, /*replace=*/true);
      dir = staged->path();
    } else {
      dir = io::prepare_file_directory(target.resolved, io::OutputKind::tune);
      lock = io::DirectoryLock(dir);
    }
    io::write_file_atomically(dir / "tune.json", spec.document.dump(2) + "\n");
    io::write_file_atomically(dir / kEngine, engine_json(o.engine).dump(2) + "\n");
  }
  // history.csv: rewritten with the complete kept rows (a killed tune may have left half a
  // line), then one row appended and flushed per evaluation.
  std::string history = history_header(spec);
  for (std::size_t i = 0; i < known.size(); ++i) history += history_row(spec, static_cast<long>(i), known[i]);
  io::write_file_atomically(dir / kHistory, history);
  std::ofstream out(dir / kHistory, std::ios::binary | std::ios::app);
  if (!out) throw io::IoError(fmt::format("cannot append to {}", (o.out / kHistory).string()));
  if (o.prepared) o.prepared(known);
  double best = std::numeric_limits<double>::infinity();
  for (const Evaluation& e : known) best = std::min(best, e.objective);
  TuneResult r = run_tune(
      spec, jobs, known,
      [&](long index, const Evaluation& e) {
        out << history_row(spec, index, e);
        out.flush();
        if (!out) throw io::IoError(fmt::format("cannot write {}", (o.out / kHistory).string()));
        best = std::min(best, e.objective);
        if (progress) progress(index, e, best);
      },
      stop, o.engine, o.spread);
  out.close();
  io::write_file_atomically(dir / "best.json", best_json(spec, r).dump(2) + "\n");
  if (r.best >= 0)
    io::write_file_atomically(dir / "tuned.suite.json",
                              tuned_suite(spec, r.history[static_cast<std::size_t>(r.best)].values).dump(2) + "\n");
  if (o.figures) r.figure_problem = o.figures(dir);  // the last files, before the swap
  if (staged) staged->commit();
  return r;
}

std::string progress_line(const TuneSpec& spec, long index, const Evaluation& e, double best) {
  return fmt::format("{}: evaluation {}/{}: objective {} (best {}){}\n", spec.name, index + 1, spec.evaluations,
                     e.objective, best, e.n_failed ? fmt::format(", {} scenarios failed", e.n_failed) : "");
}

std::string infeasible_message(const TuneSpec& spec) { return fmt::format("{}: no evaluation was feasible", spec.name); }

std::string at_bound_warning(const TuneSpec& spec, const std::string& pointer) {
  return fmt::format("{}: the best {} lies within 1 % of its range's bound: the optimum may be outside the range, "
                     "and a comparison using it is not yet fair",
                     spec.name, io::printable(pointer));
}

}  // namespace sgfpt::tune
