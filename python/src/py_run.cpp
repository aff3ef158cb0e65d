// sgfpt.run, sgfpt.validate and Run.to_dir: one experiment in process, its series in memory.
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "py_common.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/simulation.hpp>

namespace sgfpt::python {
namespace {
namespace fs = std::filesystem;

// The descriptor read the way `sgfpt run` reads it (load_descriptor), `every` set at
// /output/every before validation so that a bad value is reported there.
ExperimentConfig load(const Source& s, std::optional<long> every) {
  nlohmann::json j = s.json("descriptor");
  if (every && j.is_object() && (!j.contains("output") || j["output"].is_object()))
    j["output"]["every"] = *every;
  return io::parse_descriptor(j, s.is_path ? fs::path(s.text).parent_path() : fs::current_path());
}

// Every row of the run, row-major: t and then the header's other columns.
class Collector final : public RowSink {
 public:
  Collector(std::size_t columns, long rows_hint) {
    data_.reserve(columns * static_cast<std::size_t>(std::clamp(rows_hint, 1L, 1L << 16)));
  }
  void row(const Row& r) override {
    data_.push_back(r.t);
    data_.insert(data_.end(), r.values.begin(), r.values.end());
  }
  std::vector<double> take() { return std::move(data_); }

 private:
  std::vector<double> data_;
};

// A (rows x columns) float64 array owning `v`'s memory.
py::array_t<double> matrix(std::vector<double>&& v, std::size_t columns) {
  auto* owned = new std::vector<double>(std::move(v));
  py::capsule free_it(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  const auto rows = static_cast<py::ssize_t>(columns ? owned->size() / columns : 0);
  const auto cols = static_cast<py::ssize_t>(columns);
  return py::array_t<double>({rows, cols}, {cols * py::ssize_t(sizeof(double)), py::ssize_t(sizeof(double))},
                             owned->data(), free_it);
}

py::tuple run(const Source& source, std::optional<long> every, bool work_limit, double max_output) {
  const WorkLimit limit(work_limit);
  std::optional<ExperimentConfig> config;
  std::vector<std::string> header;
  std::vector<double> data;
  std::string summary, experiment;
  call_interruptibly([&] {  // the reading too: a large fuzzy file takes a while
    config = load(source, every);  // DescriptorError before any work
    const ExperimentConfig& c = *config;
    io::check_output_limit(c, max_output, "max_output=");
    Simulation sim(c);
    header = sim.header();
    // output.format none keeps no series in memory either: a run timed or summarised only.
    const bool keep = c.output_format != OutputFormat::none;
    Collector rows(header.size(), keep ? sim.cycles_total() / std::max(1, c.output_every) + 1 : 0);
    const RunSummary s = sim.run(keep ? &rows : nullptr, io::interrupt_flag());
    if (!sim.finished()) io::throw_if_interrupted(fmt::format("run {} stopped at t = {} s", c.name, s.t_end));
    data = rows.take();
    summary = io::summary_json(c, s).dump(2) + "\n";
    experiment = io::to_json(c).dump(2) + "\n";
  });
  std::vector<std::string> inputs;
  for (const fs::path& p : io::input_files(*config)) inputs.push_back(p.string());
  if (source.is_path) inputs.push_back(source.text);  // as `sgfpt run`: to_dir never replaces it
  const std::size_t columns = header.size();
  return py::make_tuple(header, matrix(std::move(data), columns), summary, experiment, inputs);
}

// The most bytes of a series of `rows` rows in `format`, with its sidecar (io::estimate_output's).
double series_bound(OutputFormat format, const std::vector<std::string>& header, std::size_t rows) {
  const auto numbers = static_cast<double>(rows) * static_cast<double>(header.size());
  double names = 0;
  for (const std::string& h : header) names += static_cast<double>(h.size() + 4);  // the sidecar quotes them too
  switch (format) {
    case OutputFormat::csv: return names + numbers * io::kCsvBytesPerNumber;
    case OutputFormat::npy: return static_cast<double>(io::NpySeriesWriter::header_bytes(header.size())) + 8 * numbers + names + 128;
    case OutputFormat::none: break;
  }
  return 0;
}

// The files of `sgfpt run` (io::run_experiment) from a run's data: staged, put in place whole,
// the series in the format experiment.json names.
void write_run(const std::string& out, bool force, const std::vector<std::string>& header,
               const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
               const std::string& summary, const std::string& experiment,
               const std::vector<std::string>& inputs, double max_output) {
  const std::optional<OutputFormat> format =
      io::output_format_of(nlohmann::json::parse(experiment, nullptr, /*allow_exceptions=*/false));
  if (!format) throw py::value_error("the run's experiment.json names no known /output/format");
  const bool series_file = *format != OutputFormat::none;
  if (series_file && (values.ndim() != 2 || static_cast<std::size_t>(values.shape(1)) != header.size() ||
                      header.empty()))
    throw py::value_error(fmt::format("the series must be a matrix of {} columns", header.size()));
  const auto rows = series_file ? static_cast<std::size_t>(values.shape(0)) : 0, cols = header.size();
  const double bytes = series_bound(*format, header, rows) + static_cast<double>(summary.size() + experiment.size());
  if (bytes > max_output)
    throw io::OutputRefused(fmt::format("the run's files would be up to {}, above the output limit of {} "
                                        "(max_output=; a larger one, or 0 for no limit, writes them)",
                                        io::byte_size(bytes), io::limit_size(max_output)));
  const std::vector<fs::path> input_paths(inputs.begin(), inputs.end());
  const io::OutputTarget target = io::check_output(out, io::OutputKind::run, force, input_paths);
  const double* a = values.data();
  call_interruptibly([&] {  // `values` stays alive: the caller holds it
    io::StagedDirectory dir(target.resolved, io::OutputKind::run, force);
    try {
      io::write_file_atomically(dir.path() / "experiment.json", experiment);
      if (const std::unique_ptr<io::SeriesWriter> series = io::open_series_writer(*format, dir.path(), header)) {
        for (std::size_t i = 0; i < rows; ++i) {
          // A long series takes seconds to write: Ctrl-C stops it, and the staged directory goes.
          if ((i & 4095) == 0) io::throw_if_interrupted(fmt::format("{} was not written", out));
          Row r;
          r.t = a[i * cols];
          r.values = std::span<const double>(a + i * cols + 1, cols - 1);
          series->row(r);
        }
        series->close();
      }
      io::write_file_atomically(dir.path() / "summary.json", summary);
      dir.commit();
    } catch (const io::IoError& e) {
      throw io::IoError(dir.as_final(e.what()));  // the file as the user knows it
    }
  });
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<Source>(m, "Source")
      .def(py::init([](bool is_path, std::string text) { return Source{is_path, std::move(text)}; }),
           py::arg("is_path"), py::arg("text"));
  m.def("validate", [](const Source& s, bool work_limit) {
    const WorkLimit limit(work_limit);
    std::string resolved;
    call_interruptibly([&] { resolved = io::to_json(load(s, std::nullopt)).dump(); });
    return resolved;
  }, py::arg("source"), py::arg("work_limit") = true);
  m.def("run", &run, py::arg("source"), py::arg("every") = py::none(), py::arg("work_limit") = true,
        py::arg("max_output") = io::kDefaultMaxOutput);
  m.def("write_run", &write_run, py::arg("out"), py::arg("force"), py::arg("header"),
        py::arg("values"), py::arg("summary"), py::arg("experiment"), py::arg("inputs"),
        py::arg("max_output") = io::kDefaultMaxOutput);
  // max_output= as --max-output reads it (sgfpt/_source.py).
  m.def("parse_size", [](const std::string& text) { return io::parse_size(text); });
  m.def("size_syntax", [] { return std::string(io::kSizeSyntax); });
  m.def("default_max_output", [] { return io::kDefaultMaxOutput; });
}

}  // namespace sgfpt::python
