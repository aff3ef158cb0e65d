// /output/format (docs/model.md §10): series.npy holds series.csv's doubles bit for bit (a
// differential test: the CSV parsed by strtod, the .npy read by the parser below, written from
// NumPy's format description and not from our writer), "none" writes no series and the same
// summary, a bad value is a descriptor error at /output/format, and the readers of series.csv
// refuse such runs by name.
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.hpp"
#include "suite_test_util.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/io/work_limit.hpp>

namespace fs = std::filesystem;
using namespace sgfpt;
using cli_test::slurp;
using nlohmann::json;

namespace {

const std::string kPaper = std::string(SGFPT_SOURCE_DIR) + "/experiments/paper/";

struct Csv {
  std::vector<std::string> header;
  std::vector<double> values;  // row-major
};

Csv read_csv(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  Csv c;
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) c.values.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return c;
}

// A .npy file of format 1.0 as NumPy documents it (numpy.lib.format): magic, version 1.0, a
// little-endian uint16 header length, the dict padded with spaces and ended by '\n'.
struct Npy {
  std::string dict;
  std::size_t data_offset = 0;
  std::uint64_t rows = 0, cols = 0;
  std::vector<std::uint64_t> bits;  // the data, as stored (little-endian '<f8')
};

Npy read_npy(const fs::path& file) {
  const std::string b = slurp(file);
  Npy n;
  EXPECT_GE(b.size(), 10u);
  if (b.size() < 10) return n;
  EXPECT_EQ(b.substr(0, 6), std::string("\x93NUMPY"));
  EXPECT_EQ(b[6], '\x01');
  EXPECT_EQ(b[7], '\x00');
  const std::size_t len = static_cast<unsigned char>(b[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(b[9])) << 8);
  n.data_offset = 10 + len;
  EXPECT_LE(n.data_offset, b.size());
  n.dict = b.substr(10, len);
  EXPECT_EQ(n.dict.back(), '\n');
  std::smatch m;
  const std::regex re(R"(^\{'descr': '<f8', 'fortran_order': False, 'shape': \((\d+), (\d+)\), \} *\n$)");
  EXPECT_TRUE(std::regex_match(n.dict, m, re)) << n.dict;
  if (m.size() == 3) {
    n.rows = std::stoull(m[1].str());
    n.cols = std::stoull(m[2].str());
  }
  EXPECT_EQ(b.size() - n.data_offset, n.rows * n.cols * 8);
  for (std::size_t p = n.data_offset; p + 8 <= b.size(); p += 8) {
    std::uint64_t u = 0;
    for (int k = 7; k >= 0; --k) u = (u << 8) | static_cast<unsigned char>(b[p + static_cast<std::size_t>(k)]);
    n.bits.push_back(u);
  }
  return n;
}

std::uint64_t bits_of(double x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

ExperimentConfig with_format(const std::string& paper, OutputFormat f) {
  ExperimentConfig c = io::load_descriptor(kPaper + paper);
  c.output_format = f;
  return c;
}

class OutputFormatTest : public cli_test::ScratchTest {};

}  // namespace

TEST_F(OutputFormatTest, NpyHoldsTheDoublesOfSeriesCsvBitForBit) {
  // fully_soft_adaptive: 10000 rows of 19 columns, more than one of the writer's 1 MiB blocks.
  io::run_experiment(with_format("fully_soft_adaptive.json", OutputFormat::csv), dir_ / "csv", false);
  io::run_experiment(with_format("fully_soft_adaptive.json", OutputFormat::npy), dir_ / "npy", false);
  EXPECT_FALSE(fs::exists(dir_ / "npy" / "series.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "csv" / "series.npy"));
  EXPECT_FALSE(fs::exists(dir_ / "csv" / "series.json"));

  const Csv csv = read_csv(dir_ / "csv" / "series.csv");
  const Npy npy = read_npy(dir_ / "npy" / "series.npy");
  EXPECT_EQ(npy.data_offset % 64, 0u);
  EXPECT_EQ(npy.cols, csv.header.size());
  EXPECT_EQ(npy.rows, 10000u);
  ASSERT_EQ(npy.rows * npy.cols, csv.values.size());
  ASSERT_EQ(npy.bits.size(), csv.values.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < csv.values.size(); ++i) differ += npy.bits[i] != bits_of(csv.values[i]);
  EXPECT_EQ(differ, 0u);

  const json sidecar = json::parse(slurp(dir_ / "npy" / "series.json"));
  EXPECT_EQ(sidecar["file"], "series.npy");
  EXPECT_EQ(sidecar["rows"], npy.rows);
  EXPECT_EQ(sidecar["columns"].get<std::vector<std::string>>(), csv.header);

  // The same run otherwise: experiment.json differs in /output/format alone, which the default
  // (csv) leaves out, so that descriptors resolve as before the key existed.
  json a = json::parse(slurp(dir_ / "csv" / "experiment.json")), b = json::parse(slurp(dir_ / "npy" / "experiment.json"));
  EXPECT_FALSE(a["output"].contains("format")) << a["output"];
  EXPECT_EQ(b["output"]["format"], "npy");
  b["output"].erase("format");
  EXPECT_EQ(a, b);
}

TEST_F(OutputFormatTest, NoneWritesNoSeriesAndTheSameSummary) {
  io::run_experiment(with_format("soft_adaptive.json", OutputFormat::csv), dir_ / "csv", false);
  io::run_experiment(with_format("soft_adaptive.json", OutputFormat::none), dir_ / "none", false);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "none")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".sgfpt-manifest.jsonl", ".sgfpt-output.json", "experiment.json", "summary.json"}));
  json a = json::parse(slurp(dir_ / "csv" / "summary.json")), b = json::parse(slurp(dir_ / "none" / "summary.json"));
  for (json* s : {&a, &b}) s->erase("provenance"), s->erase("wall_time_s");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["status"], "ok");
}

TEST_F(OutputFormatTest, AnEmptySeriesIsAValidNpy) {
  {
    io::NpySeriesWriter w(dir_ / "series.npy", {"t", "q1"});
    w.close();
  }
  const Npy n = read_npy(dir_ / "series.npy");
  EXPECT_EQ(n.rows, 0u);
  EXPECT_EQ(n.cols, 2u);
  // 10 bytes, the dict with room for a 20-digit count (78), '\n': 89, rounded up to 128 (the
  // size numpy.save gives a small array's header too).
  EXPECT_EQ(n.data_offset, 128u);
  EXPECT_EQ(json::parse(slurp(dir_ / "series.json"))["rows"], 0);
}

// RLIMIT_FSIZE of this process for a scope, SIGXFSZ ignored meanwhile (so that a write past it
// fails with EFBIG instead of ending the process).
struct FileSizeLimit {
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = old_;
    r.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

// A failed write throws from row() at once, so that the run stops there (a full disk is not
// found out at the end of a long run); so does a row of the wrong width.
TEST_F(OutputFormatTest, WriteFailuresAndWrongRowsThrowFromTheRow) {
  const std::vector<std::string> header{"t", "q1", "q2"};
  const std::vector<double> values{1.0, 2.0};
  Row r;
  r.values = values;
  // row() throws, within `rows` rows, an IoError whose message holds `text`; so does close().
  const auto expect_row_fails = [&r](io::SeriesWriter& w, long rows, const std::string& text) {
    long written = 0;
    try {
      for (; written < rows; ++written) {
        r.t = static_cast<double>(written);
        w.row(r);
      }
      ADD_FAILURE() << "row() did not throw in " << rows << " rows";
    } catch (const io::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
    EXPECT_THROW(w.close(), io::IoError);
    return written;
  };
  // /dev/full: every write fails (ENOSPC), the header's already.
  EXPECT_THROW(io::NpySeriesWriter("/dev/full", header), io::IoError);
  EXPECT_THROW(io::CsvSeriesWriter("/dev/full", header), io::IoError);
  // A file that may not grow past 64 KiB (RLIMIT_FSIZE; EFBIG, SIGXFSZ ignored): the first
  // block (1 MiB) fails, after 43690 rows of 3 doubles or some 100000 rows of "t,1,2".
  for (const bool npy : {true, false}) {
    const FileSizeLimit limit(64 * 1024);
    std::unique_ptr<io::SeriesWriter> w;
    const fs::path file = dir_ / (npy ? "limited.npy" : "limited.csv");
    if (npy) w = std::make_unique<io::NpySeriesWriter>(file, header);
    else w = std::make_unique<io::CsvSeriesWriter>(file, header);
    const long written = expect_row_fails(*w, 1000000, "cannot write " + file.string() + ": File too large; the run "
                                                       "stopped there, at t = ");
    EXPECT_LT(written, 200000) << npy;
  }
  io::NpySeriesWriter w(dir_ / "s.npy", header);
  const std::vector<double> short_row{1.0};
  r.values = short_row;
  EXPECT_EQ(expect_row_fails(w, 1, "a row of 2 values, the header has 3 columns"), 0);
  EXPECT_FALSE(fs::exists(dir_ / "s.json"));  // no sidecar for a failed series

  // series.csv: a row wider than the header would overrun its text block; it is refused.
  io::CsvSeriesWriter c(dir_ / "s.csv", header);
  const std::vector<double> long_row(40, 1.0);
  r.values = long_row;
  EXPECT_EQ(expect_row_fails(c, 1, "a row of 41 values, the header has 3 columns"), 0);
}

TEST(OutputFormatDescriptor, DefaultIsCsvAndBadValuesNameThePointer) {
  json j = json::parse(slurp(kPaper + "affine_adaptive.json"));
  EXPECT_EQ(io::parse_descriptor(j).output_format, OutputFormat::csv);
  EXPECT_EQ(io::to_json(io::parse_descriptor(j))["output"], json({{"every", 1}}));  // csv: left out
  j["output"]["format"] = "npy";
  const ExperimentConfig npy = io::parse_descriptor(j);
  EXPECT_EQ(npy.output_format, OutputFormat::npy);
  EXPECT_EQ(io::parse_descriptor(io::to_json(npy)), npy);  // experiment.json runs the same run
  for (const json& bad : {json("parquet"), json(1), json("CSV")}) {
    j["output"]["format"] = bad;
    try {
      io::parse_descriptor(j);
      ADD_FAILURE() << bad;
    } catch (const io::DescriptorError& e) {
      ASSERT_EQ(e.issues().size(), 1u) << e.what();
      EXPECT_EQ(e.issues()[0].pointer, "/output/format");
      EXPECT_NE(e.issues()[0].message.find("csv, npy, none"), std::string::npos) << e.issues()[0].message;
    }
  }
}

TEST_F(OutputFormatTest, TheCommandLineRefusesABadFormatWithExit2) {
  json j = json::parse(slurp(kPaper + "affine_adaptive.json"));
  j["output"]["format"] = "hdf5";
  const fs::path file = write("bad.json", j.dump());
  const cli_test::Result r = sgfpt("run " + cli_test::quoted(file) + " --out " + cli_test::quoted(dir_ / "out"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("/output/format"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown output format 'hdf5'; expected one of csv, npy, none"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(OutputFormatTest, PlotRefusesARunWithoutSeriesCsvByName) {
  for (OutputFormat f : {OutputFormat::npy, OutputFormat::none}) {
    const std::string name = f == OutputFormat::npy ? "npy" : "none";
    ExperimentConfig c = with_format("affine_nonadaptive.json", f);
    c.duration = 0.1;
    const fs::path run = dir_ / name;
    io::run_experiment(c, run, false);
    const auto before = suite_test::files_below(run);
    for (const std::string& args : {"plot " + cli_test::quoted(run),
                                    "plot --overlay " + cli_test::quoted(run) + " " + cli_test::quoted(run) +
                                        " --out " + cli_test::quoted(dir_ / "overlay")}) {
      const cli_test::Result r = sgfpt(args);
      EXPECT_EQ(r.status, 3) << args << "\n" << r.err;  // as a run without data rows
      EXPECT_NE(r.err.find(run.string() + ": the run has no series.csv because it was written with "
                                          "output.format \"" + name + "\""),
                std::string::npos)
          << r.err;
    }
    EXPECT_EQ(suite_test::files_below(run), before);  // nothing written into it
  }
}

TEST_F(OutputFormatTest, ASuiteOfNoneRunsHasTheSummaryAndStatsOfCsvRuns) {
  auto suite = [&](const std::string& format) {
    json base = json::parse(suite_test::quick_base(0.5, 10));
    base["output"]["format"] = format;
    const json s = {{"name", "formats"},
                    {"grid", {{"name", "g"}, {"base", base}, {"parameters", {{"/controller/adaptation/A", {-2, -8}}}}}}};
    const fs::path file = write(format + ".suite.json", s.dump());
    const cli_test::Result r = sgfpt("suite " + cli_test::quoted(file) + " --out " + cli_test::quoted(dir_ / format) + " -q");
    EXPECT_EQ(r.status, 0) << r.err;
  };
  suite("csv");
  suite("none");
  EXPECT_EQ(suite_test::without_wall_times(slurp(dir_ / "none" / "summary.csv")),
            suite_test::without_wall_times(slurp(dir_ / "csv" / "summary.csv")));
  EXPECT_EQ(slurp(dir_ / "none" / "stats.csv"), slurp(dir_ / "csv" / "stats.csv"));
  EXPECT_FALSE(slurp(dir_ / "none" / "stats.csv").empty());
  EXPECT_TRUE(fs::exists(dir_ / "csv" / "g-0001" / "series.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "none" / "g-0001" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "none" / "g-0001" / "series.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "none" / "g-0001" / "series.npy"));
}

TEST(OutputFormatDescriptor, ValidateEstimatesTheFormatsFile) {
  ExperimentConfig c = io::load_descriptor(kPaper + "affine_adaptive.json");  // 10000 cycles
  c.output_format = OutputFormat::npy;
  io::OutputEstimate o = io::estimate_output(c, io::estimate_work(c));
  EXPECT_NE(io::describe_work(c, io::estimate_work(c), o)
                .find("estimated series.npy: 10000 rows (one per control cycle) of 19 numbers, "),
            std::string::npos);
  // The data, its 128-byte header and series.json (the 19 column names, the row count).
  EXPECT_GT(o.series, 10000.0 * 19 * 8 + 128 + 19 * 4);
  EXPECT_LT(o.series, 10000.0 * 19 * 8 + 128 + 1000);
  c.output_format = OutputFormat::none;
  o = io::estimate_output(c, io::estimate_work(c));
  EXPECT_NE(io::describe_work(c, io::estimate_work(c), o).find("no series file (output.format none)"), std::string::npos);
  EXPECT_EQ(o.series, 0.0);
}
