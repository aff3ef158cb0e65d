// Reading SUNDIALS' published example outputs (shipped by Debian's libsundials-dev).
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace sgfpt::test {

// The text of SGFPT_SUNDIALS_EXAMPLES_DIR/relative, or of relative.gz (through gzip -dc);
// nullopt if neither exists.
inline std::optional<std::string> read_example_output(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(SGFPT_SUNDIALS_EXAMPLES_DIR) / relative;
  if (std::ifstream in{path}; in) {
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::filesystem::path gz = path;
  gz += ".gz";
  if (!std::filesystem::exists(gz)) return std::nullopt;
  const std::string command = "gzip -dc '" + gz.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string text;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    text.append(buffer, got);
  if (pclose(pipe) != 0) return std::nullopt;
  return text;
}

inline std::string example_path(const std::string& relative) {
  return (std::filesystem::path(SGFPT_SUNDIALS_EXAMPLES_DIR) / relative).string();
}

// Half a unit in the last printed digit of a value printed as %.{digits}e.
inline double half_unit_printed(double printed, int digits_after_point) {
  if (printed == 0.0) return 0.5 * std::pow(10.0, -digits_after_point);
  const double exponent = std::floor(std::log10(std::fabs(printed)));
  return 0.5 * std::pow(10.0, exponent - digits_after_point);
}

}  // namespace sgfpt::test
