/// @file
/// Accuracy studies (docs/model.md §12, issue 3): how far a candidate integrator's trajectory is from a
/// tight CVODE reference at the control instants, closed loop (the candidate drives the full
/// controller) and open loop (the candidate integrates the plant under the reference run's
/// recorded Q_k: pure integration error).
///
/// A study file:
/// @code{.json}
///   {"name": "paper_euler", "experiment": "../paper/fully_soft_adaptive.json",  (or inline)
///    "reference": {"kind": "cvode", "method": "adams", "rtol": 1e-12, "atol": 1e-14},
///    "candidates": [{"kind": "euler", "steps": [1e-3, 5e-4]},
///                   {"kind": "cvode", "method": "bdf", "rtols": [1e-4, 1e-6], "atol": 1e-12}],
///    "modes": ["closed_loop", "open_loop"]}
/// @endcode
/// Fixed-step kinds (euler, semi_implicit_euler, rk4, arkode with a fixed step) take a ladder
/// "steps", adaptive ones (cvode, arkode) a ladder "rtols"; a candidate's other fields are the
/// integrator's, plus an optional "label" (the `integrator` column; default euler, rk4,
/// cvode_bdf, `arkode_<table>`, `arkode_<table>_fixed`, ...). Every setting is validated by
/// parse_descriptor as the experiment's /integrator, so the integrator rules live in one place.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <sgfpt/config.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/simulation.hpp>

namespace sgfpt::accuracy {

/// Closed loop: each candidate runs the controller; open loop: it replays the reference's Q_k.
enum class AccuracyMode { closed_loop, open_loop };
const char* to_string(AccuracyMode m);  ///< "closed_loop" or "open_loop"

/// One integrator of a study, with its ladder of settings.
struct AccuracyCandidate {
  std::string label;                   ///< the `integrator` column of accuracy.csv
  bool fixed_step = false;             ///< ladder of steps (true) or of rtols (false)
  std::vector<double> settings;        ///< the ladder, as given
  std::vector<IntegratorConfig> runs;  ///< one resolved integrator per setting
};

/// An accuracy study (docs/model.md §12): candidates against a reference, per mode.
struct AccuracyStudy {
  std::string name;  ///< the study's name
  std::string description;  ///< free text
  ExperimentConfig experiment;  ///< resolved; its own integrator is replaced in every run
  IntegratorConfig reference;   ///< adaptive cvode or arkode
  std::vector<AccuracyCandidate> candidates;  ///< in study order
  std::vector<AccuracyMode> modes;  ///< closed_loop, open_loop or both
  std::filesystem::path experiment_file;  ///< the experiment's descriptor file; empty when inline
};

/// The reference when the study names none (issue 3); absent rtol/atol/method of a given
/// reference take these values too.
/// @{
inline constexpr double kReferenceRtol = 1e-12, kReferenceAtol = 1e-14;
/// @}
/// The tolerances of an adaptive SUNDIALS integrator (cvode, arkode): the reference's; throws
/// std::logic_error for another kind.
double& rtol_of(IntegratorConfig& i);
double atol_of(const IntegratorConfig& i);  ///< the absolute tolerance of cvode or arkode; throws std::logic_error for another kind

/// The reference's self-convergence run tightens rtol by this factor (docs/model.md §12).
inline constexpr double kSelfConvergenceFactor = 100.0;
/// Errors below this multiple of the reference's self-convergence are not resolved: the order
/// fits leave them out.
inline constexpr double kResolutionFactor = 10.0;

/// Validates the whole study (DescriptorError with every problem at its JSON pointer into the
/// study file; a problem inside an experiment file names that file). `dir`: the directory that
/// relative experiment paths start from.
AccuracyStudy parse_study(const nlohmann::json& j, const std::filesystem::path& dir);
AccuracyStudy load_study(const std::filesystem::path& file);  ///< reads `file` and parse_study()s it (experiment paths relative to its directory)
/// The files a study reads besides the study file itself: the experiment's descriptor (when
/// named by path) and what the experiment reads (fuzzy files): an output must not replace them.
std::vector<std::filesystem::path> study_inputs(const AccuracyStudy& s);
/// The resolved study (study.json): every default filled in; parse_study(to_json(s)) == s.
nlohmann::json to_json(const AccuracyStudy& s);

// ---- running ----

/// The trajectory of one run at the control instants t_0 … t_N (N + 1 samples of q), the Q_k it
/// held, and its summary.
struct Trajectory {
  std::vector<Eigen::VectorXd> q;  ///< n per sample
  std::vector<Eigen::VectorXd> Q;  ///< Q_k held in cycle k
  RunSummary summary;  ///< as the run's summary.json
  bool ok() const { return summary.status == RunStatus::ok; }  ///< the run ended with status ok
};

/// Runs `experiment` with `integrator`, closed loop, or open loop under `inputs` when given.
Trajectory simulate(const ExperimentConfig& experiment, const IntegratorConfig& integrator,
                    const std::vector<Eigen::VectorXd>* inputs);

/// The error of a trajectory against the reference over the control instants.
struct TrajectoryError {
  double max = 0.0;    ///< max_k ||q_k − q_ref,k||∞
  double rms = 0.0;    ///< sqrt(mean_k ||q_k − q_ref,k||∞²)
  double final = 0.0;  ///< at t_end
};
/// Over the instants both trajectories reached; nothing when `a` failed or is shorter.
std::optional<TrajectoryError> compare(const Trajectory& a, const Trajectory& reference);

/// One run of a candidate: a line of accuracy.csv.
struct AccuracyRow {
  std::string label;  ///< the candidate's label
  double setting = 0.0;  ///< its step or rtol
  AccuracyMode mode = AccuracyMode::closed_loop;  ///< closed or open loop
  std::optional<TrajectoryError> error;  ///< nothing when the run failed
  RunSummary summary;                    ///< status, message, cost
};

/// How far the reference is from its own tightened run, per mode (docs/model.md §12).
struct SelfConvergence {
  AccuracyMode mode = AccuracyMode::closed_loop;  ///< closed or open loop
  std::optional<double> max_difference;  ///< max_k ||q_tight − q_ref||∞; nothing if tight failed
  RunSummary tight;                      ///< the tightened reference run
  std::optional<double> smallest_error;  ///< the smallest error_max reported in this mode
  /// The reference resolves every error reported in this mode.
  bool below_reported_errors() const {
    return max_difference && (!smallest_error || *max_difference < *smallest_error);
  }
};

/// The order of convergence of a fixed-step candidate (a line of orders.csv).
struct OrderFit {
  std::string label;  ///< the candidate's label
  AccuracyMode mode = AccuracyMode::closed_loop;  ///< closed or open loop
  std::optional<double> order;  ///< nothing with fewer than 2 resolved points
  int points = 0;  ///< resolved points in the fit
};

/// Everything a study found: the files of its directory are written from it.
struct AccuracyResult {
  RunSummary reference;  ///< the reference run's summary
  std::vector<SelfConvergence> self_convergence;  ///< one per mode of the study
  std::vector<AccuracyRow> rows;                  ///< candidate × setting × mode, in study order
  std::vector<OrderFit> orders;                   ///< fixed-step candidates × modes
  double wall_time_s = 0.0;  ///< of the whole study
};

/// Thrown when the reference run itself fails (the study has nothing to compare against).
class ReferenceFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One line per finished run (reference, its tightened twins, every candidate setting).
using AccuracyProgress = std::function<void(const std::string& line)>;
AccuracyResult run_study(const AccuracyStudy& s, const AccuracyProgress& progress = {});  ///< runs every candidate against the reference; throws ReferenceFailed

/// Least-squares slope of log(error) over log(step) of the points with error above `floor`.
OrderFit fit_order(const AccuracyResult& r, const std::string& label, AccuracyMode mode,
                   double floor);

// ---- writing ----

/// @{
/// The header lines of accuracy.csv, orders.csv and failures.csv.
inline constexpr const char* kAccuracyHeader =
    "integrator,setting,mode,error_max,error_rms,error_final,rhs_evaluations,steps,wall_time_s";
inline constexpr const char* kOrdersHeader = "integrator,mode,order";
inline constexpr const char* kFailuresHeader = "integrator,setting,mode,status,t_end,message";
/// @}

/// For results that must not depend on the machine (committed tables, `--no-timings`): every
/// wall time becomes NaN, written as an empty CSV cell or null, and the work-precision figure
/// leaves out its wall-time panel.
void drop_timings(AccuracyResult& r);

/// @{
/// The study's files (accuracy.csv, orders.csv, failures.csv, reference.json) as text.
std::string accuracy_csv(const AccuracyResult& r);
std::string orders_csv(const AccuracyResult& r);
std::string failures_csv(const AccuracyResult& r);
nlohmann::json reference_json(const AccuracyStudy& s, const AccuracyResult& r);
/// @}
/// Warnings worth a line on stderr (a reference that is not converged enough).
std::vector<std::string> reference_warnings(const AccuracyResult& r);

/// Draws the figures of a study into its staged directory, before it is renamed; returns what
/// could not be drawn (empty when drawn). The study never calls the plotter: `sgfpt accuracy`
/// gives plot::draw_accuracy_figures (<sgfpt/plot/plot_studies.hpp>).
using StudyFigures = std::function<std::string(const std::filesystem::path& staged)>;

/// Writes accuracy.csv, orders.csv, failures.csv, reference.json, study.json into a staged
/// directory, then calls `figures` (if any) on it, and renames it to `out`. A figure that cannot
/// be drawn is not fatal: `figures`' message is returned (empty when drawn). Throws IoError.
std::string write_study(const AccuracyStudy& s, const AccuracyResult& r,
                        const std::filesystem::path& out, bool force,
                        const StudyFigures& figures = {});

}  // namespace sgfpt::accuracy
