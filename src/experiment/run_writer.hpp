// The files of one run (SPEC 10): series.csv (streamed), summary.json, experiment.json,
// written into a temporary directory that is renamed into place when complete.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "sgfpt/simulation.hpp"

namespace sgfpt::experiment {

// A file-system failure (cannot create, write or rename); the CLI exits 1.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kSeriesHeader =
    "t,q1,q2,dq1,dq2,q1_nom,q2_nom,ddq1_des,ddq2_des,ddq1_def,ddq2_def,ddq1_real,ddq2_real,"
    "Q1,Q2,alpha1,alpha2,buffer1,buffer2";

// Streams rows to a CSV file; numbers in shortest round-trip form. No allocation per row.
class CsvSeriesWriter final : public RowSink {
 public:
  explicit CsvSeriesWriter(const std::filesystem::path& file);
  ~CsvSeriesWriter() override;
  CsvSeriesWriter(const CsvSeriesWriter&) = delete;
  CsvSeriesWriter& operator=(const CsvSeriesWriter&) = delete;

  void row(const Row& r) override;
  void close();  // flushes; throws IoError if anything failed to be written

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path path_;
  bool failed_ = false;
};

nlohmann::json summary_json(const ExperimentConfig& c, const RunSummary& s);

// A directory filled under a temporary name next to `final_dir` and renamed to it by commit().
// Destroyed without commit(), it removes the temporary directory.
class StagedDirectory {
 public:
  StagedDirectory(std::filesystem::path final_dir, bool force);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return tmp_; }
  void commit();

 private:
  std::filesystem::path final_, tmp_;
  bool force_, committed_ = false;
};

// Writes text to `file` through a temporary name and a rename.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

// Runs one experiment into `out` (SPEC 10). Throws IoError on file-system failure; a numerical
// failure is the summary's status.
RunSummary run_experiment(const ExperimentConfig& c, const std::filesystem::path& out, bool force);

}  // namespace sgfpt::experiment
