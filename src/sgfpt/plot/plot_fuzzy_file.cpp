// `sgfpt plot --fuzzy FILE.fll|FILE.fis`: the file's input sets and its input–output curve, the
// curve evaluated as a descriptor's {"file": …} evaluates it (docs/cli.md).
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <fmt/format.h>

#include <fl/Headers.h>

#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>
#include <sgfpt/io/model_files.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;

namespace {

std::string fuzzy_csv_number(double x) { return std::isfinite(x) ? number(x) : "NaN"; }

}  // namespace

std::vector<Figure> prepare_fuzzy_file(const std::string& file, const std::string& name) {
  std::function<double(double)> y;
  std::unique_ptr<fl::Engine> engine;
  std::string path;
  try {
    io::fuzzy_file_work([&](const std::atomic<bool>* stop) {
      const io::FuzzyFileText f = io::read_fuzzy_file(file);
      y = fuzzy_io::fuzzy_evaluator(f.text, f.format, file, fuzzy_io::EvalPath::automatic, stop);
      path = fuzzy_io::automatic_path(f.text, f.format, file, stop);
      engine = fuzzy_io::import_fuzzy_engine(f.text, f.format, file, stop);  // its terms, for the sets
    });
  } catch (const fuzzy_io::FuzzyFileError& e) {
    throw PlotInputError(fmt::format("--fuzzy: {}", e.what()));
  }
  const fl::InputVariable* in = engine->getInputVariable(0);
  const fl::OutputVariable* outv = engine->getOutputVariable(0);
  const double a = in->getMinimum(), b = in->getMaximum();

  std::string data = "# x,y";
  for (std::size_t t = 0; t < in->numberOfTerms(); ++t) data.append(",").append(figure_text(in->getTerm(t)->getName()));  // (GCC 12: no "," + s)
  data += "\n";
  constexpr int kSamples = 1200;
  for (int i = 0; i <= kSamples; ++i) {
    const double x = i == kSamples ? b : a + (b - a) * i / kSamples;
    data += fmt::format("{},{}", number(x), fuzzy_csv_number(y(x)));
    for (std::size_t t = 0; t < in->numberOfTerms(); ++t)
      data += fmt::format(",{}", fuzzy_csv_number(in->getTerm(t)->membership(x)));
    data += "\n";
  }

  const std::string d = quote(name + ".dat");
  std::string body = "set label 10 " +
                     quote(fmt::format("{}: {} input sets, {} ({})", fs::path(file).filename().string(),
                                       in->numberOfTerms(), outv->getName(), path)) +
                     " at screen 0.5, screen 0.975 center noenhanced font ',15'\n";
  body += "set multiplot layout 2,1 margins 0.1,0.74,0.1,0.92 spacing 0,0.08\n";
  body += fmt::format("set xrange [{}:{}]\nset key outside right top noenhanced\n", number(a), number(b));
  body += "set ylabel " + quote("membership of " + in->getName()) + " noenhanced\nset yrange [-0.05:1.05]\nplot ";
  for (std::size_t t = 0; t < in->numberOfTerms(); ++t)
    body += fmt::format("{}{} using 1:{} with lines lw 2 lc rgb '{}' title {}", t ? ", \\\n  " : "", d,
                        t + 3, kColors[t % 8], quote(in->getTerm(t)->getName()));
  body += "\nset xlabel " + quote(in->getName()) + " noenhanced\nset ylabel " +
          quote(outv->getName()) + " noenhanced\nset autoscale y\n";
  body += fmt::format("plot {} using 1:2 with lines lw 2.5 lc rgb '{}' title {}\nunset multiplot\n", d,
                      kColors[0], quote(outv->getName() + "(" + in->getName() + ")"));
  return {{name, body, {{name + ".dat", std::move(data)}}}};
}

}  // namespace sgfpt::plot
