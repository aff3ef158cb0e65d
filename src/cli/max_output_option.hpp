// --max-output SIZE (run, suite, validate): the most bytes one run's files may be estimated at
// (sgfpt/io/work_limit.hpp). Checked while the command line is parsed: a bad size is exit 2
// before anything is read or written.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <sgfpt/io/work_limit.hpp>

namespace sgfpt::cli {

inline CLI::Option* add_max_output_option(CLI::App& sub, double& bytes) {
  return sub
      .add_option_function<std::string>(
          "--max-output", [&bytes](const std::string& v) { bytes = io::parse_size(v).value(); },
          "refuse a run whose files are estimated above SIZE (default 1G: 1 GiB; 2G, 500M, bytes; "
          "0 or none: no limit)")
      ->type_name("SIZE")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            return io::parse_size(value) ? std::string() : std::string("expected ") + io::kSizeSyntax + ", got '" + value + "'";
          },
          "SIZE", "SIZE"));
}

}  // namespace sgfpt::cli
