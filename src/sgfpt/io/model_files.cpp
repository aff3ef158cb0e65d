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

std::shared_ptr<const FuzzySystem> load_fuzzy_system(const std::filesystem::path& file) {
  const std::optional<FuzzyFormat> format = fuzzy_format_of(file);
  if (!format) {
    throw FuzzyFileError(fmt::format("'{}': expected a fuzzylite .fll or a MATLAB .fis file",
                                     file.string()));
  }
  std::string text;
  try {
    text = read_input_file(file, "fuzzy system");
  } catch (const DescriptorError& e) {
    throw FuzzyFileError(e.issues().front().message);
  }
  return fuzzy_system_from_text(text, *format, file.string());
}

ModelConfig load_model_file(const std::filesystem::path& file) {
  return load_descriptor_fragment(file, "/controller/model", "model").controller.model;
}

}  // namespace sgfpt::io
