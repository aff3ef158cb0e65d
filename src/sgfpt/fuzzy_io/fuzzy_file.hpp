/// @file
/// Fuzzy systems from files (docs/model.md §5.1): fuzzylite FLL (.fll) and MATLAB FIS (.fis), read with
/// fuzzylite. A Takagi–Sugeno system whose every part we can evaluate ourselves is compiled into
/// sgfpt::TakagiSugenoSystem (same results as fuzzylite's Engine to rounding); any other valid
/// system is evaluated through fuzzylite's Engine, one clone per approximator (per thread).
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <sgfpt/fuzzy/fuzzy_system.hpp>

namespace fl {
class Engine;
}

namespace sgfpt::fuzzy_io {

/// A file that cannot be used as a fuzzy approximator; what() is the whole message.
struct FuzzyFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown by the loaders below when their stop flag became true (a signal arrived): the load was
/// abandoned; io::load_fuzzy_system turns it into io::Interrupted.
struct FuzzyLoadStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A fuzzy file's format: fuzzylite's FLL or MATLAB's FIS.
enum class FuzzyFormat { fll, fis };

/// By extension, case-insensitive: .fll, .fis; nullopt for anything else.
std::optional<FuzzyFormat> fuzzy_format_of(const std::filesystem::path& file);
const char* fuzzy_format_name(FuzzyFormat f);  ///< "FLL", "FIS"

/// Checks and compiles (or wraps) the system in `text`, the content of a .fll or .fis file.
/// Throws FuzzyFileError for a parse failure, not exactly one input and one output variable, an
/// invalid term (see check_engine in fuzzy_file.cpp) or an engine that is not ready (fuzzylite's
/// status). `origin` names the system in FuzzySystem::origin. Time linear in the text; with
/// `stop`, throws FuzzyLoadStopped soon after *stop becomes true. This layer reads no file:
/// io::load_fuzzy_system (<sgfpt/io/model_files.hpp>) reads one and calls this.
std::shared_ptr<const FuzzySystem> fuzzy_system_from_text(const std::string& text,
                                                          FuzzyFormat format,
                                                          const std::string& origin,
                                                          const std::atomic<bool>* stop = nullptr);

/// fuzzylite's Engine of the text, checked as above (for cross-checks); `origin` names it in
/// messages.
std::unique_ptr<fl::Engine> import_fuzzy_engine(const std::string& text, FuzzyFormat format,
                                                const std::string& origin,
                                                const std::atomic<bool>* stop = nullptr);

/// Our evaluator of the engine when every part of it is one we evaluate exactly as fuzzylite
/// does; otherwise nullopt and `why_not` says what is not.
std::optional<TakagiSugenoSystem> compile_takagi_sugeno(const fl::Engine& engine,
                                                        std::string& why_not);

}  // namespace sgfpt::fuzzy_io
