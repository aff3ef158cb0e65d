/// @file
/// Bounds on the work of one run, checked by parse_descriptor so that a descriptor that would
/// run for days (or overflow a counter) is refused before anything starts, and the estimate
/// `sgfpt validate` prints on stderr.
#pragma once

#include <optional>
#include <string>

#include <sgfpt/config.hpp>

namespace sgfpt::io {

/// Always enforced (structural): T / step substeps per control period (the count is a long, and
/// more substeps than this would make one control cycle cost seconds).
inline constexpr double kMaxSubstepsPerPeriod = 1e6;
/// Enforced unless disabled (--no-work-limit): fixed step, control cycles × substeps; adaptive
/// SUNDIALS step (cvode, arkode without a step), control cycles. Either is hours of CPU time.
inline constexpr double kMaxIntegratorSteps = 1e10;
inline constexpr double kMaxAdaptiveCycles = 1e9;  ///< the adaptive limit: control cycles

/// Process-wide (default on), read by every parse_descriptor. The CLI sets it once, before any
/// descriptor is parsed; the Python package lifts it while any call that asked so runs.
void set_work_limit(bool enabled);
/// Whether the work limit is enforced (set_work_limit).
bool work_limit_enabled();

/// The work of one run, as estimate_work computes it and `sgfpt validate` prints it.
struct WorkEstimate {
  long cycles = 0;                         ///< control cycles N
  std::optional<double> substeps;          ///< per period (fixed step)
  std::optional<double> integrator_steps;  ///< N × substeps (fixed step)
  std::optional<double> rhs_evaluations;   ///< integrator steps × evaluations per step
  double series_rows = 0;                  ///< ceil(N / output.every) (+ the header of csv); 0 for none
  double series_bytes = 0;                 ///< series_rows × the format's bytes per row
};

/// Bytes per series.csv row (19 numbers in shortest round-trip form): 287 to 367 on the paper's
/// six runs. An estimate on the high side, not a bound.
inline constexpr double kSeriesBytesPerRow = 370;

/// Bytes per series.npy row of the same 19 columns (8 each; the header is under 1 kB).
inline constexpr double kNpyBytesPerRow = 8 * 19;

/// A count in full below 1e15 ("1000000000000"), else "1.23e+15".
std::string count(double x);

/// A size in bytes for people: "370 B", "12.3 kB", "4.5 MB", "1.2 GB", "3.4 TB".
std::string byte_size(double bytes);

/// Of a validated configuration.
WorkEstimate estimate_work(const ExperimentConfig& c);

/// The lines `sgfpt validate` prints on stderr ("estimated work: ...", "estimated series.csv: ..."
/// or its format's file).
std::string describe_work(const ExperimentConfig& c, const WorkEstimate& w);

}  // namespace sgfpt::io
