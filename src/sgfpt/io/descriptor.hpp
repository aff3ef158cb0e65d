/// @file
/// Experiment descriptor (docs/model.md §9): JSON -> validated, fully resolved ExperimentConfig.
/// This layer is the only code that knows JSON; the core sees only sgfpt::ExperimentConfig.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/config.hpp>
#include <sgfpt/io/descriptor_error.hpp>

namespace sgfpt::io {

/// Validates the whole descriptor and fills in every default (docs/model.md §1-9). Throws DescriptorError
/// listing every problem found (unknown keys, wrong types, out-of-range values, inconsistent
/// fields), each at its JSON pointer. Fuzzy files (/controller/model/fuzzy/{sin,cos}/file) are
/// read relative to `base` (empty: the current directory).
ExperimentConfig parse_descriptor(const nlohmann::json& j, const std::filesystem::path& base = {});

/// Reads and parses a descriptor file (fuzzy files relative to its directory). An unreadable file
/// (or anything but a regular file of at most 64 MiB: input_file.hpp), a JSON syntax error (with
/// line, column and byte), a duplicate key, nesting deeper than 64 levels or a number out of
/// double range is a DescriptorError too.
ExperimentConfig load_descriptor(const std::filesystem::path& file);

/// Reads a file holding one object of a descriptor given alone (a sigmoid at
/// "/controller/adaptation/sigmoid", a model at "/controller/model", ...) and validates it by the
/// descriptor's own rules: the object is placed at `pointer` in a minimal valid descriptor (SGFPT
/// adaptation, so that a sigmoid is checked) and the issues' pointers are made relative to the
/// file again, their messages prefixed with its name. A file that is a whole descriptor (an object
/// with "controller") is parsed as that descriptor. Fuzzy files are read relative to the file's
/// directory; `what` names the file's content in read errors.
ExperimentConfig load_descriptor_fragment(const std::filesystem::path& file,
                                          std::string_view pointer, std::string_view what);

/// The same for an object already read (e.g. given inline on the command line): `source` names
/// it in the messages, fuzzy files are read relative to `base`.
ExperimentConfig load_descriptor_fragment(const nlohmann::json& fragment,
                                          const std::filesystem::path& base,
                                          std::string_view pointer, std::string_view source);

/// The entry of `known` closest to `key` when it is close: equal ignoring case, or within
/// Levenshtein distance 2 (ignoring case) and that distance is smaller than both lengths (so
/// that "x" does not suggest "A"). "" when nothing is close.
std::string did_you_mean(const std::string& key, const std::vector<std::string>& known);

}  // namespace sgfpt::io
