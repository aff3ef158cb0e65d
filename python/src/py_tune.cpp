// sgfpt.tune: the work of `sgfpt tune`, in process (tune::tune_into writes the directory for
// both), with the GIL released and Ctrl-C stopping it as a signal stops the CLI.
#include <filesystem>
#include <system_error>

#include <pybind11/stl.h>

#include "py_common.hpp"
#include <sgfpt/io/console.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/plot/plot_studies.hpp>
#include <sgfpt/suite/suite_runner.hpp>
#include <sgfpt/tune/tune.hpp>

namespace sgfpt::python {
namespace {

// As load_tune reads a file: the strict checks first, then the document's own key order (that of
// tune.json, which resume compares).
tune::TuneSpec load_spec(const Source& s) {
  if (s.is_path) return tune::load_tune(s.text);
  (void)io::parse_json_text(s.text, "tune descriptor (JSON text)");
  return tune::tune_from_json(nlohmann::ordered_json::parse(s.text), s.base());
}

// What the CLI says on stderr at the end (no evaluation feasible; a best parameter at its bound),
// for the Python layer to issue as warnings.
std::vector<std::string> run_tune(const Source& source, const std::string& out, int jobs, bool resume,
                                  bool force, bool quiet, const std::string& engine) {
  // resume/force and jobs are checked by the Python layer (_tune.py), the only caller.
  const WorkLimit limit(true);  // as `sgfpt tune`, which has no --no-work-limit
  std::vector<std::string> warnings;
  call_interruptibly([&] {
    const tune::TuneSpec spec = load_spec(source);
    tune::TuneOutput o{.out = out, .force = force, .resume = resume, .jobs = jobs, .inputs = {},
                       .engine = engine == "batch" ? suite::Engine::batch : suite::Engine::scalar};
    if (source.is_path) o.inputs.emplace_back(source.text);
    suite::check_engine(o.engine);  // SGFPT_BATCH_TARGET: a SuiteUsageError, before DIR is touched
    o.figures = [&](const std::filesystem::path& dir) {  // as the CLI: the convergence figure, last
      return plot::draw_study_figures(dir, out, plot::tune_figures, "the convergence figure", "");
    };
    tune::TuneProgress progress;
    if (!quiet)
      progress = [&](long index, const tune::Evaluation& e, double best) {
        io::print_quietly(stderr, tune::progress_line(spec, index, e, best));  // a closed stderr: dropped
      };
    // With force, an existing DIR is replaced only by a complete tune: a stopped one leaves it.
    std::error_code unknown;  // an unreadable DIR: tune_into says why
    const bool replacing = force && std::filesystem::exists(out, unknown);
    tune::TuneResult r;
    try {
      r = tune::tune_into(spec, o, progress, io::interrupt_flag());
    } catch (const io::Interrupted& e) {  // what is left, in this API's words
      const std::string left = replacing ? out + " is left as it was (a replacement is swapped in only when complete)"
                                     : out + "/history.csv keeps the evaluations made; tune(..., resume=True) continues it";
      throw io::Interrupted(e.signal(), std::string(e.what()) + "; tune " + spec.name + " stopped: " + left);
    }
    if (!r.figure_problem.empty()) warnings.push_back(r.figure_problem);
    if (r.best < 0) warnings.push_back(tune::infeasible_message(spec));
    for (const std::string& p : r.at_bound) warnings.push_back(tune::at_bound_warning(spec, p));
  });
  return warnings;
}

}  // namespace

void bind_tune(py::module_& m) {
  m.def("tune", &run_tune, py::arg("source"), py::arg("out"), py::arg("jobs"), py::arg("resume"),
        py::arg("force"), py::arg("quiet"), py::arg("engine"));
}

}  // namespace sgfpt::python
