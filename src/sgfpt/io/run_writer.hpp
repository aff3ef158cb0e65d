/// @file
/// The files of one run (docs/model.md §10): series.csv (streamed), summary.json, experiment.json,
/// written into a temporary directory that is renamed into place when complete.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/simulation.hpp>

namespace sgfpt::io {

/// The header of the pendulum's series under fpt (the paper's runs); in general a run's header is
/// Simulation::header().
inline constexpr const char* kSeriesHeader =
    "t,q1,q2,dq1,dq2,q1_nom,q2_nom,ddq1_des,ddq2_des,ddq1_def,ddq2_def,ddq1_real,ddq2_real,"
    "Q1,Q2,alpha1,alpha2,buffer1,buffer2";

/// Streams rows to a CSV file; numbers in shortest round-trip form. No allocation per row.
class CsvSeriesWriter final : public RowSink {
 public:
  /// header: the columns, "t" first (Simulation::header()).
  CsvSeriesWriter(const std::filesystem::path& file, const std::vector<std::string>& header);
  ~CsvSeriesWriter() override;
  CsvSeriesWriter(const CsvSeriesWriter&) = delete;
  CsvSeriesWriter& operator=(const CsvSeriesWriter&) = delete;

  void row(const Row& r) override;  ///< writes one row (throws nothing: a failure is reported by close())
  void close();  ///< flushes; throws IoError if anything failed to be written

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path path_;
  bool failed_ = false;
  std::vector<char> buffer_;  // one row's text, sized for the header's columns
};

/// summary.json of a run of `c` (docs/model.md §10), with this process's provenance().
nlohmann::json summary_json(const ExperimentConfig& c, const RunSummary& s);


/// Runs one experiment into `out` (docs/model.md §10), staged and put in place whole (with `replace`, over
/// an existing run directory). Throws IoError on file-system failure and Interrupted when a
/// signal stops it (its temporary directory is removed); a numerical failure is the summary's
/// status.
/// `clean_stale` as for StagedDirectory.
RunSummary run_experiment(const ExperimentConfig& c, const std::filesystem::path& out, bool replace,
                          bool clean_stale = true);

}  // namespace sgfpt::io
