// sgfpt.run_suite and sgfpt.run_accuracy: the work of `sgfpt suite` and `sgfpt accuracy`, in
// process, with the GIL released and Ctrl-C stopping it as a signal stops the CLI.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "py_common.hpp"
#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/suite/suite.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::python {
namespace {
namespace fs = std::filesystem;

// As Suite::load does for a file: the strict checks first, then the document's own key order,
// which orders grids and samples.
// Every run's output estimated too, and refused above max_output (suite::load_checked).
suite::Suite load_suite(const Source& s, long max_runs, double max_output, suite::SuiteOutputEstimate& e) {
  const auto load = [&](const suite::ConfigVisitor& visit) {
    if (s.is_path) return suite::Suite::load(s.text, max_runs, visit);
    (void)io::parse_json_text(s.text, "suite (JSON text)");
    return suite::Suite::from_json(nlohmann::ordered_json::parse(s.text), s.base(), max_runs, visit);
  };
  return suite::load_checked(load, max_output, "max_output=", &e);
}

int run_suite(const Source& source, const std::string& out, int jobs, bool resume, bool force,
              bool quiet, long max_runs, bool work_limit, const std::string& engine, double max_output) {
  // resume/force and jobs are checked by the Python layer (_suite.py), the only caller.
  const WorkLimit limit(work_limit);
  suite::SuiteOptions o;
  o.out = out;
  o.jobs = jobs;
  o.resume = resume;
  o.force = force;
  o.quiet = quiet;
  o.engine = engine == "batch" ? suite::Engine::batch : suite::Engine::scalar;  // _suite.py checked it
  o.max_output = max_output;
  std::vector<fs::path> inputs;
  if (source.is_path) inputs.emplace_back(source.text);
  suite::check_suite_output(o, inputs);  // a refused DIR is said before a large suite is expanded
  suite::check_engine(o);
  int code = 0;
  call_interruptibly([&] {
    // Validating every run of a large suite takes a while: without the GIL too.
    suite::SuiteOutputEstimate estimate;
    const suite::Suite s = load_suite(source, max_runs, max_output, estimate);
    if (!quiet)
      io::print_quietly(stderr, fmt::format("{}: {} runs, estimated output {}\n", s.name(), s.size(),
                                            suite::output_message(s, estimate)));  // a closed stderr: dropped
    try {
      code = suite::run_suite(s, o);
    } catch (const io::Interrupted& e) {  // the CLI's advice, in this API's words
      std::string what = e.what();
      const std::string cli = "`sgfpt suite ... --resume`";
      if (const auto at = what.find(cli); at != std::string::npos) what.replace(at, cli.size(), "run_suite(..., resume=True)");
      throw io::Interrupted(e.signal(), what);
    }
  });
  return code;
}

std::vector<std::string> run_accuracy(const Source& source, const std::string& out, bool force,
                                      bool quiet, bool figures, bool timings, bool work_limit,
                                      const std::string& gnuplot, const std::string& formats) {
  const WorkLimit limit(work_limit);
  const std::vector<std::string> format_list = plot::parse_formats(formats, "formats");
  std::vector<std::string> warnings;
  call_interruptibly([&] {  // the reading too: a study's set-up can take a while
    const accuracy::AccuracyStudy study =
        source.is_path ? accuracy::load_study(source.text)
                       : accuracy::parse_study(source.json("accuracy study"), source.base());
    std::vector<fs::path> inputs = accuracy::study_inputs(study);
    if (source.is_path) inputs.emplace_back(source.text);
    const io::OutputTarget target = io::check_output(out, io::OutputKind::accuracy, force, inputs);
    accuracy::AccuracyProgress progress;
    if (!quiet) progress = [](const std::string& line) { io::print_quietly(stderr, line + "\n"); };
    accuracy::AccuracyResult result = accuracy::run_study(study, progress);
    if (!timings) accuracy::drop_timings(result);
    accuracy::StudyFigures draw;
    if (figures)
      draw = [&](const fs::path& staged) {
        return plot::draw_accuracy_figures(staged, target.resolved, gnuplot, format_list);
      };
    const std::string figure = accuracy::write_study(study, result, target.resolved, force, draw);
    warnings = accuracy::reference_warnings(result);
    if (!figure.empty()) warnings.push_back(figure);
  });
  return warnings;
}

}  // namespace

void bind_suite(py::module_& m) {
  m.def("run_suite", &run_suite, py::arg("source"), py::arg("out"), py::arg("jobs"),
        py::arg("resume"), py::arg("force"), py::arg("quiet"), py::arg("max_runs"),
        py::arg("work_limit"), py::arg("engine"), py::arg("max_output"));
  m.def("default_max_runs", [] { return suite::kDefaultMaxRuns; });
  m.def("max_runs_ceiling", [] { return suite::kMaxRunsCeiling; });
  m.def("run_accuracy", &run_accuracy, py::arg("source"), py::arg("out"), py::arg("force"),
        py::arg("quiet"), py::arg("figures"), py::arg("timings"), py::arg("work_limit"),
        py::arg("gnuplot"), py::arg("formats"));
}

}  // namespace sgfpt::python
