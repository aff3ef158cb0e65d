/// @file
/// The files a model reads, at the I/O layer: a fuzzy system file (.fll, .fis) named by
/// /controller/model/fuzzy/{sin, cos}, read bounded like every input file (input_file.hpp) and
/// turned into a system by the fuzzy_io layer (which reads no file itself), and MODEL.json
/// (`sgfpt fuzzy export`, `sgfpt plot --fuzzy`).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <sgfpt/config.hpp>
#include <sgfpt/fuzzy/fuzzy_system.hpp>
#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>

namespace sgfpt::io {

/// Reads, checks and compiles (or wraps) the system in `file` (fuzzy_system_from_text, the
/// file's path naming it in FuzzySystem::origin). Throws FuzzyFileError for a missing or
/// unreadable file, an extension other than .fll/.fis, and everything fuzzy_system_from_text
/// refuses, its message printable (io/printable.hpp: the file's control characters escaped);
/// Interrupted when a signal arrives meanwhile.
///
/// Loaded once per content: the system (or the error) is kept per (path, content) in a
/// per-process cache of the 8 most recently used files (at most 64 MiB of their text besides
/// the last one), so that every run of a suite naming the same file shares one load. The file
/// is read on every call and compared with the cached text: a changed file is loaded anew.
/// Thread-safe; concurrent calls for the same file wait for one load.
std::shared_ptr<const FuzzySystem> load_fuzzy_system(const std::filesystem::path& file);

/// Runs `work`, which calls fuzzy_io's loaders on a fuzzy file's text, with sgfpt's stop flag
/// (interrupt_flag()) to pass them, the way load_fuzzy_system runs its own: a FuzzyFileError
/// leaves with its message printable, a FuzzyLoadStopped as Interrupted.
void fuzzy_file_work(const std::function<void(const std::atomic<bool>* stop)>& work);

/// A fuzzy file's text and format.
struct FuzzyFileText {
  std::string text;              ///< the file's content
  fuzzy_io::FuzzyFormat format;  ///< by its extension
};
/// The file read and checked as load_fuzzy_system reads it (`sgfpt fuzzy eval` builds its
/// evaluators from this); throws FuzzyFileError likewise.
FuzzyFileText read_fuzzy_file(const std::filesystem::path& file);

/// A fuzzylite dataset (.fld), read bounded; throws FuzzyFileError (a gzipped file: decompress
/// it first).
std::vector<fuzzy_io::DatasetRow> read_fuzzy_dataset(const std::filesystem::path& file);

/// The model of MODEL.json: a whole descriptor (its /controller/model) or a /controller/model
/// object alone (fuzzy files relative to MODEL.json's directory). Throws DescriptorError, with
/// pointers into the file (a model object's own pointers start at "/").
ModelConfig load_model_file(const std::filesystem::path& file);

}  // namespace sgfpt::io
