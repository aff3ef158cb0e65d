/// @file
/// What sgfpt computes for a fuzzy file (`sgfpt fuzzy eval`, docs/model.md §5.1): the system
/// evaluated by the path a descriptor's {"file": …} takes (compiled or fuzzylite's Engine), or by
/// a forced one, and fuzzylite's datasets (.fld) to compare it with.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <sgfpt/fuzzy/fuzzy_system.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>

namespace sgfpt::fuzzy_io {

/// Which evaluator: the one a descriptor would use, or one forced.
enum class EvalPath {
  automatic,  ///< the descriptor's: compiled where the file compiles, else the Engine
  compiled,   ///< sgfpt's TakagiSugenoSystem
  fuzzylite   ///< fuzzylite's Engine
};

/// One row of a dataset: its first two columns (input, output).
struct DatasetRow {
  double x;  ///< the input (first column)
  double y;  ///< fuzzylite's output (second column; NaN where no rule fired)
};

/// The text of a fuzzylite dataset (.fld; io::read_fuzzy_dataset reads one): a header line of
/// variable names, then rows of numbers separated by blanks, "nan" allowed. Throws
/// FuzzyFileError naming `origin` and the line for a row with fewer than two numbers, or no row.
std::vector<DatasetRow> parse_dataset(const std::string& text, const std::string& origin);

/// x ↦ y of the system of `text` (a .fll/.fis of `format`, `origin` naming it) by `path`;
/// NaN where no rule fires. Throws FuzzyFileError for a file the descriptor would refuse, and
/// for `compiled` on a system that does not compile (saying why); FuzzyLoadStopped as
/// fuzzy_system_from_text. Not thread-safe.
std::function<double(double)> fuzzy_evaluator(const std::string& text, FuzzyFormat format,
                                              const std::string& origin, EvalPath path,
                                              const std::atomic<bool>* stop = nullptr);

/// "compiled" or "fuzzylite": the path `automatic` takes for the system of `text`.
std::string automatic_path(const std::string& text, FuzzyFormat format, const std::string& origin,
                           const std::atomic<bool>* stop = nullptr);

/// Shortest round-trip form of y ("nan", "inf", "-inf" for non-finite values).
std::string shortest(double y);

}  // namespace sgfpt::fuzzy_io
