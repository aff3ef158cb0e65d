/// @file
/// The files a model reads, at the I/O layer: a fuzzy system file (.fll, .fis) named by
/// /controller/model/fuzzy/{sin, cos}, read bounded like every input file (input_file.hpp) and
/// turned into a system by the fuzzy_io layer (which reads no file itself), and MODEL.json
/// (`sgfpt fuzzy export`, `sgfpt plot --fuzzy`).
#pragma once

#include <filesystem>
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
/// refuses.
std::shared_ptr<const FuzzySystem> load_fuzzy_system(const std::filesystem::path& file);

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
