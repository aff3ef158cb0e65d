#include <sgfpt/plot/plot.hpp>

#include <fmt/format.h>

#include <sgfpt/io/interrupt.hpp>

#include <sgfpt/plot/plot_run.hpp>
#include <sgfpt/plot/plot_studies.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;

std::vector<Figure> prepare_directory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw PlotInputError(fmt::format("{}: no such directory", dir.string()));
  std::vector<Figure> figures;
  auto add = [&figures](std::vector<Figure> more) {
    for (Figure& f : more) figures.push_back(std::move(f));
  };
  if (is_run_dir(dir)) add(run_figures(dir));
  if (is_suite_dir(dir)) add(suite_figures(dir));
  if (is_accuracy_dir(dir)) add(accuracy_figures(dir));
  if (is_tune_dir(dir)) add(tune_figures(dir));
  if (figures.empty()) {
    require_csv_series(dir);  // a whole run, written without series.csv
    // Part of a run: name what is missing.
    std::vector<std::string> missing;
    bool some = false;
    for (const char* f : {"series.csv", "summary.json", "experiment.json"}) {
      if (fs::is_regular_file(dir / f, ec)) some = true;
      else missing.push_back(f);
    }
    if (some) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      throw PlotInputError(fmt::format(
          "{} is an incomplete run directory: {} missing (a run holds series.csv, summary.json "
          "and experiment.json)", dir.string(), list));
    }
    throw PlotInputError(fmt::format(
        "{} holds nothing to draw: expected a run (series.csv, summary.json, experiment.json), a "
        "suite (summary.csv, suite.json), an accuracy study (accuracy.csv) or a tune (history.csv, tune.json)", dir.string()));
  }
  return figures;
}

void draw(const fs::path& dir, const std::vector<Figure>& figures, const std::string& gnuplot,
          const std::vector<std::string>& formats) {
  check_outputs(figure_outputs(dir, figures, formats));  // before the first write: a refusal changes nothing
  write_data(dir, figures);
  write_scripts(dir, figures);
  const std::string program = find_gnuplot(gnuplot);
  for (const Figure& f : figures) render(program, dir, f.name, formats);
}

std::string draw_study_figures(const fs::path& dir, const fs::path& out,
                               const std::function<std::vector<Figure>(const fs::path&)>& figures,
                               const std::string& what, const std::string& gnuplot,
                               const std::vector<std::string>& formats) {
  try {
    draw(dir, figures(dir), gnuplot, formats);
  } catch (const io::Interrupted&) {
    throw;  // the study stops
  } catch (const GnuplotMissing& e) {
    return fmt::format("{} The data are written; draw the figure later with `sgfpt plot {}`.", e.what(), out.string());
  } catch (const std::exception& e) {  // PlotInputError, NothingToDraw, IoError from gnuplot: keep the data
    return fmt::format("{} was not drawn: {}", what, e.what());
  }
  return {};
}

}  // namespace sgfpt::plot
