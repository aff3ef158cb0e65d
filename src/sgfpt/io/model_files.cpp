// The files a model reads (model_files.hpp).
#include <sgfpt/io/model_files.hpp>

#include <optional>
#include <string>

#include <fmt/format.h>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>

namespace sgfpt::io {
using namespace sgfpt::fuzzy_io;  // the layer below

FuzzyFileText read_fuzzy_file(const std::filesystem::path& file) {
  const std::optional<FuzzyFormat> format = fuzzy_format_of(file);
  if (!format) {
    throw FuzzyFileError(fmt::format("'{}': expected a fuzzylite .fll or a MATLAB .fis file",
                                     file.string()));
  }
  try {
    return {read_input_file(file, "fuzzy system"), *format};
  } catch (const DescriptorError& e) {
    throw FuzzyFileError(e.issues().front().message);
  }
}

std::shared_ptr<const FuzzySystem> load_fuzzy_system(const std::filesystem::path& file) {
  const FuzzyFileText f = read_fuzzy_file(file);
  return fuzzy_system_from_text(f.text, f.format, file.string());
}

std::vector<DatasetRow> read_fuzzy_dataset(const std::filesystem::path& file) {
  if (file.extension() == ".gz")  // Debian ships its datasets plain: no zlib for this
    throw FuzzyFileError(fmt::format("dataset '{}' is gzipped; decompress it first (gunzip -k)",
                                     file.string()));
  try {
    return parse_dataset(read_input_file(file, "fuzzylite dataset"), file.string());
  } catch (const DescriptorError& e) {
    throw FuzzyFileError(e.issues().front().message);
  }
}

ModelConfig load_model_file(const std::filesystem::path& file) {
  return load_descriptor_fragment(file, "/controller/model", "model").controller.model;
}

}  // namespace sgfpt::io
