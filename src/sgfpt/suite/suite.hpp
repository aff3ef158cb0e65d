/// @file
/// Experiment suites (issue 4): a suite file lists experiments, grids (cartesian products of
/// values at JSON pointers into a base descriptor) and Monte Carlo blocks (counter-based samples
/// at such pointers). A Suite is validated as a whole when loaded (every generated descriptor is
/// parsed) and expands into its runs on demand, one index at a time, so memory stays flat in the
/// number of runs.
///
/// Suite file:
/// @code
///   {"name": "...", "description": "...",
///    "experiments": ["path.json" | {inline descriptor}, ...],
///    "grid": {"name": "grid", "base": "path.json" | {...}, "parameters": {"/ptr": [v, ...], ...}}
///            or an array of such blocks,
///    "monte_carlo": {"name": "mc", "base": ..., "samples": N, "seed": S,
///                    "design": "independent" | "latin_hypercube" | "sobol",
///                    "scramble": "none" | "digital_shift" (sobol only),
///                    "parameters": {"/ptr": {"uniform": [a, b]} | {"normal": [mean, sd]} |
///                                   {"lognormal": [mu, sigma]} |
///                                   {"truncated_normal": [mean, sd, low, high]} |
///                                   {"index": offset}, ...}}
///            or an array of such blocks}
/// @endcode
/// Paths are relative to the file that contains them: a descriptor path and a fuzzy file given
/// in a grid value to the suite file, a fuzzy file inside a descriptor file to that descriptor. Run order: experiments, then grid blocks, then Monte
/// Carlo blocks, each in document order; a grid's product varies its last parameter fastest.
/// Suite and block names are 1-64 characters of [A-Za-z0-9._-], not starting with a dot.
/// Run ids: a listed experiment's name (characters outside [A-Za-z0-9._-] become '_', a leading
/// dot too, and it is cut to 128 characters); for a
/// block "<block name>-<index>", the index zero-padded to max(4, digits of count - 1). Ids must be
/// unique. Parameter values apply to the base as written; where a pointer's path is missing from
/// it, the missing part is taken from the base's resolved form (its defaults), so a pointer must
/// exist in the resolved base. A generated descriptor is named "<base name>-<run id>".
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/config.hpp>
#include <sgfpt/io/descriptor_error.hpp>

namespace sgfpt::suite {

/// The distribution of a Monte Carlo parameter (docs/suites.md). `index` is not random: the
/// integer offset + sample index (e.g. a noise generator's seed).
enum class Distribution { uniform, normal, lognormal, truncated_normal, index };

/// How a Monte Carlo block places its samples (docs/suites.md).
enum class Design { independent, latin_hypercube, sobol };
/// The Sobol design's scrambling: none, or a random digital shift from the seed.
enum class Scramble { none, digital_shift };

/// A Monte Carlo parameter: the value at `pointer`, sampled per run.
struct SampledParameter {
  std::string pointer;  ///< JSON pointer into the base descriptor
  Distribution distribution = Distribution::uniform;  ///< see Distribution
  /// @{
  /// uniform [a, b), normal (mean, sd), lognormal (mu, sigma), truncated_normal (mean, sd)
  double p1 = 0.0, p2 = 1.0;
  double p3 = 0.0, p4 = 0.0;  ///< truncated_normal: low, high
  std::int64_t offset = 0;    ///< index: the value of sample 0
/// @}
};

/// A grid parameter: the values taken at `pointer`.
struct GridParameter {
  std::string pointer;  ///< JSON pointer into the base descriptor
  nlohmann::ordered_json values;  ///< non-empty array
};

/// A grid or Monte Carlo block of a suite.
struct SuiteBlock {
  /// @{
  /// Grid or Monte Carlo.
  enum class Kind { grid, monte_carlo } kind = Kind::grid;
  /// @}
  std::string name;              ///< run id prefix
  std::string pointer;           ///< of the block in the suite file, e.g. "/grid" or "/grid/1"
  nlohmann::json base;           ///< as written (paths already read)
  nlohmann::json resolved_base;  ///< to_json(parse_descriptor(base))
  std::vector<GridParameter> grid;  ///< grid: the parameters, the last varying fastest
  std::vector<SampledParameter> sampled;  ///< Monte Carlo: the sampled parameters
  long samples = 0;  ///< Monte Carlo: sample count
  std::uint64_t seed = 0;  ///< Monte Carlo: the seed
  Design design = Design::independent;  ///< Monte Carlo: the sampling design
  Scramble scramble = Scramble::none;   ///< Monte Carlo, sobol: the scrambling
  /// Monte Carlo, latin_hypercube: π_p per parameter (empty for index ones), 4 bytes a sample.
  std::vector<std::vector<std::uint32_t>> strata;
  long run_count = 0;  ///< runs of the block
  int id_width = 4;  ///< digits of the run ids' index
};

/// One run, generated from the suite and its index.
struct SuiteRun {
  long index = 0;  ///< 0 … size() − 1
  std::string id;  ///< the run id (its directory's name)
  nlohmann::json descriptor;  ///< the generated descriptor
  /// Values of the suite's varied pointers (columns()); null where this run varies none.
  std::vector<nlohmann::json> values;
  std::string block;  ///< the block's name; kExperimentsBlock for a listed experiment
  long sample = -1;  ///< the index within the block (grid or Monte Carlo); -1 for a listed experiment
};

/// The block name of the listed experiments (summary.csv's `block`, stats.csv); a grid or Monte
/// Carlo block may not take it when the suite lists experiments.
inline constexpr const char* kExperimentsBlock = "experiments";

/// At most this many runs in a suite unless the user allows more (`suite --max-runs`).
inline constexpr long kDefaultMaxRuns = 1'000'000;
/// The structural bound, whatever --max-runs says (run ids, progress and summary.csv stay sane).
inline constexpr long kMaxRunsCeiling = 1'000'000'000;

/// The rule of is_valid_suite_name, in words: for messages and references (a tune's name
/// follows it too, docs/descriptor.md).
inline constexpr const char* kSuiteNameRule = "1-64 characters of [A-Za-z0-9._-], not starting with a dot";
/// A suite or block name (it becomes part of file names): kSuiteNameRule.
bool is_valid_suite_name(const std::string& name);
/// A run id that would be the name of one of the suite directory's own files.
bool is_reserved_run_id(const std::string& id);

/// Sees run `index`'s parsed configuration while Suite::load validates it.
using ConfigVisitor = std::function<void(long index, const ExperimentConfig& config)>;

/// A validated suite: its runs, generated one index at a time.
class Suite {
 public:
  /// Reads, validates and checks every generated descriptor; throws DescriptorError (pointers
  /// into the suite file; a generated run's problem names the run and the inner pointer).
  /// More than `max_runs` runs are refused before any run is generated.
  static Suite load(const std::filesystem::path& file, long max_runs = kDefaultMaxRuns);
  /// As load(), and `visit` is called with every run's configuration, in index order, as it is
  /// validated: what a caller needs of every run (`sgfpt validate` sums the work estimates) without
  /// parsing each a second time. When load() throws, `visit` has seen only some runs.
  static Suite load(const std::filesystem::path& file, long max_runs, const ConfigVisitor& visit);
  /// As load(), from JSON already read; paths relative to `base_dir`.
  static Suite from_json(const nlohmann::ordered_json& j, const std::filesystem::path& base_dir,
                         long max_runs = kDefaultMaxRuns);
  /// As from_json(), with `visit` as load()'s.
  static Suite from_json(const nlohmann::ordered_json& j, const std::filesystem::path& base_dir,
                         long max_runs, const ConfigVisitor& visit);

  const std::string& name() const { return name_; }  ///< the suite's name
  long size() const { return total_; }  ///< the number of runs
  /// The varied pointers, in order of first appearance: summary.csv's value columns.
  const std::vector<std::string>& columns() const { return columns_; }
  /// The most joints of any run's plant: the per-joint metric columns of summary.csv.
  int joints() const { return joints_ > 0 ? joints_ : 2; }
  SuiteRun run(long index) const;  ///< run `index`, generated
  /// run(index) without its descriptor (left null): the id, block, sample and values summary.csv
  /// needs, without the cost of generating the descriptor.
  SuiteRun row(long index) const;
  /// The blocks' names in run order (kExperimentsBlock first when the suite lists experiments).
  std::vector<std::string> block_names() const;
  ExperimentConfig config(long index) const;  ///< parse_descriptor(run(index).descriptor)
  std::string run_id(long index) const;  ///< run `index`'s id
  /// Where run `index` comes from in the suite file: "/experiments/3", its block's "/grid/1".
  std::string source_pointer(long index) const;
  /// The resolved suite (DIR/suite.json): paths replaced by inline descriptors, every block an
  /// array with its name, seed and so on; loading it gives the same runs.
  const nlohmann::ordered_json& resolved() const { return resolved_; }
  /// Every file the suite reads, absolute and without repeats: the suite file itself (when
  /// loaded from one), the descriptors it names, the fuzzy files of its runs.
  const std::vector<std::filesystem::path>& input_files() const { return input_files_; }

 private:
  void finish();  // columns, counts, run id checks, validation of every run
  SuiteRun generate(long index, bool with_descriptor) const;  // run() and row()
  int joints_ = 0;

  std::string name_, description_;
  std::vector<nlohmann::json> experiments_;  // resolved descriptors
  std::vector<std::string> experiment_ids_;
  std::vector<SuiteBlock> blocks_;
  std::vector<std::string> columns_;
  long total_ = 0;
  long max_runs_ = kDefaultMaxRuns;
  nlohmann::ordered_json resolved_;
  std::vector<std::filesystem::path> input_files_;
};

/// Values of Monte Carlo sample `sample` for `params` (index i = parameter i) under the
/// independent design: a pure function (an index parameter's integer as a double).
std::vector<double> monte_carlo_values(std::uint64_t seed, long sample,
                                       const std::vector<SampledParameter>& params);
/// Values of sample `sample` of a Monte Carlo block under its design, as JSON (an index
/// parameter's an integer). A latin_hypercube block needs its `strata` (Suite fills them).
std::vector<nlohmann::json> monte_carlo_sample(const SuiteBlock& block, long sample);
/// Fills a latin_hypercube block's `strata` (nothing for other designs).
void prepare_design(SuiteBlock& block);
/// The Monte Carlo distribution's name in suite files ("uniform", …).
const char* distribution_name(Distribution d);
/// The design's name in suite files.
const char* design_name(Design d);

/// "grid-0003" style id.
std::string block_run_id(const std::string& block, long index, int width);
/// A filesystem-safe id from a descriptor name.
std::string safe_id(const std::string& name);

}  // namespace sgfpt::suite
