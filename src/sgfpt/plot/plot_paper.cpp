#include <sgfpt/plot/plot_paper.hpp>

#include <array>
#include <optional>

#include <fmt/format.h>

#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot.hpp>
#include <sgfpt/plot/plot_data.hpp>
#include <sgfpt/plot/plot_run.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

constexpr size_t kEvery = 10;  // rows kept of each series for the committed data

struct Model {
  const char* key;      // affine, soft, fully_soft
  const char* caption;  // the paper's name for it
  int first_figure;     // its non-adaptive tracking figure
};
constexpr Model kModels[] = {{"affine", "affine model", 2},
                             {"soft", "soft computing-based model", 7},
                             {"fully_soft", "fully soft computing-based model", 11}};

fs::path find_run(const fs::path& dir, const std::string& name) {
  for (const fs::path& p : {dir / "runs" / name, dir / name}) {
    require_csv_series(p);
    if (is_run_dir(p)) return p;
  }
  throw PlotInputError(fmt::format("paper run '{}' not found: expected {} or {} (run the paper "
                                   "suite or `sgfpt run experiments/paper/{}.json` first)",
                                   name, (dir / "runs" / name).string(), (dir / name).string(), name));
}

struct Errors {
  std::string status;
  double from = 0.0;
  std::array<std::optional<double>, 2> max, rms;
};

Errors errors_of(const fs::path& run) {
  const nlohmann::json s = read_json(run / "summary.json");
  Errors e;
  try {
    e.status = s.at("status").get<std::string>();
    const nlohmann::json& m = s.at("metrics");
    e.from = m.value("from", 0.0);
    for (size_t j = 0; j < 2; ++j) {
      if (m.at("max_abs_error").at(j).is_number()) e.max[j] = m["max_abs_error"][j].get<double>();
      if (m.at("rms_error").at(j).is_number()) e.rms[j] = m["rms_error"][j].get<double>();
    }
  } catch (const nlohmann::json::exception& x) {
    throw PlotInputError(fmt::format("{}: unexpected summary: {}", (run / "summary.json").string(), x.what()));
  }
  return e;
}

std::string sci(const std::optional<double>& x) { return x ? fmt::format("{:.3e}", *x) : "n/a"; }
std::string ratio(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b > 0.0 ? fmt::format("{:.0f}", *a / *b) : "n/a";
}

std::string table(const fs::path& dir) {
  std::string t;
  double from = 0.0;
  for (const Model& m : kModels) {
    const Errors n = errors_of(find_run(dir, std::string(m.key) + "_nonadaptive"));
    const Errors a = errors_of(find_run(dir, std::string(m.key) + "_adaptive"));
    from = a.from;
    for (size_t j = 0; j < 2; ++j) {
      t += fmt::format("| {} | q{} | {} | {} | {} | {} | {} | {} |\n", m.key, j + 1, sci(n.max[j]),
                       sci(a.max[j]), ratio(n.max[j], a.max[j]), sci(n.rms[j]), sci(a.rms[j]),
                       ratio(n.rms[j], a.rms[j]));
    }
    if (n.status != "ok" || a.status != "ok")
      t += fmt::format("| {} | status: non-adaptive {}, adaptive {} | | | | | | |\n", m.key,
                       n.status, a.status);
  }
  return fmt::format(
      "Tracking error |q^N - q| (rad) for t >= {} s, non-adaptive versus adaptive (SGFPT with the "
      "forgetting-buffer tuner); ratio = non-adaptive / adaptive.\n\n"
      "| model | joint | max non-adaptive | max adaptive | max ratio | rms non-adaptive | "
      "rms adaptive | rms ratio |\n|---|---|---:|---:|---:|---:|---:|---:|\n{}",
      number(from), t);
}

}  // namespace

PaperSet prepare_paper(const fs::path& dir) {
  PaperSet set;

  // Fig. 1: the tanh-generated F of the paper, K = 0.5, D = 0.6.
  const std::string sigmoid = "{\"kind\": \"tanh_generated\", \"K\": 0.5, \"D\": 0.6}\n";
  set.files.push_back({"data/fig01_sigmoid.json", sigmoid});
  for (Figure& f : prepare_fixed_point(sigmoid, "fig01_fixed_points", "data/fig01_sigmoid.json")) {
    f.body = "# Fig. 1 of the paper\n" + f.body;
    set.figures.push_back(std::move(f));
  }
  std::string captions = "| file | paper |\n|---|---|\n| fig01_fixed_points.png | Fig. 1: fixed "
                         "points of the tanh-generated F, K = 0.5, D = 0.6 |\n";

  for (const Model& m : kModels) {
    for (const char* variant : {"nonadaptive", "adaptive"}) {
      const std::string name = fmt::format("{}_{}", m.key, variant);
      const fs::path run = find_run(dir, name);
      RunPlot r = run_plot_of(run);
      r.data = "data/" + name + ".csv";
      set.files.push_back({r.data, downsampled_csv(run / "series.csv", kEvery)});
      r.span = time_span_of_text(set.files.back().text, dir / r.data);
      const bool adaptive = std::string(variant) == "adaptive";
      r.label = name;
      const int n = m.first_figure;
      auto add = [&](int number_, Figure f, const std::string& what) {
        captions += fmt::format("| {}.png | Fig. {}: {}, {} |\n", f.name, number_, what, m.caption);
        set.figures.push_back(std::move(f));
      };
      auto fig = [&](int k, const char* what) {
        r.title_prefix = fmt::format("Fig. {}, ", n + k);
        return fmt::format("fig{:02d}_{}_{}", n + k, name, what);
      };
      if (!adaptive) {
        add(n, tracking_figure(r, fig(0, "tracking")), "trajectory tracking, non-adaptive controller");
        continue;
      }
      add(n + 1, tracking_figure(r, fig(1, "tracking")), "trajectory tracking, adaptive controller");
      add(n + 2, accelerations_figure(r, fig(2, "accelerations")), "accelerations (desired, deformed, realized)");
      add(n + 3, tuning_figure(r, fig(3, "tuning")), "tuned parameters and forgetting buffer");
      if (m.first_figure == 2) {  // Fig. 6 sits between the affine and the soft model's figures
        for (Figure& f : prepare_fuzzy((find_run(dir, "fully_soft_adaptive") / "experiment.json").string(),
                                       "fig06_fuzzy_sin_cos")) {
          f.body = "# Fig. 6 of the paper\n" + f.body;
          captions += "| fig06_fuzzy_sin_cos.png | Fig. 6: sin (black), μs (blue), cos (bluish "
                      "green, dashed), μc (vermillion) |\n";
          set.figures.push_back(std::move(f));
        }
      }
    }
  }
  set.table = table(dir);
  set.files.push_back(
      {"summary.md", "# The paper's experiments, reproduced\n\n" + set.table + "\n## Figures\n\n" + captions +
                         fmt::format("\nThe figures read `data/<run>.csv`, every {}th control cycle of the "
                                     "runs' series.csv; redraw one with `gnuplot figNN_*.gp` in this "
                                     "directory.\n", kEvery)});
  return set;
}

}  // namespace sgfpt::plot
