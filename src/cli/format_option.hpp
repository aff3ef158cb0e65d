// --format (plot, accuracy, compare): the image formats of every figure the command draws. The
// list is checked while the command line is parsed, so a bad one is exit 2 before anything is
// read or written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::cli {

inline CLI::Option* add_format_option(CLI::App* sub, std::string& list) {
  return sub
      ->add_option("--format", list,
                   "image formats of every figure, a comma-separated subset of png,svg,pdf "
                   "(default png): NAME.png, NAME.svg, NAME.pdf beside NAME.gp")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            try {
              plot::parse_formats(value);
            } catch (const plot::PlotInputError& e) {
              return e.what();
            }
            return {};
          },
          "png,svg,pdf", "FORMATS"));
}

/// The formats of a list add_format_option accepted ("png" when not given).
inline std::vector<std::string> formats_of(const std::string& list) {
  return list.empty() ? std::vector<std::string>{"png"} : plot::parse_formats(list);
}

}  // namespace sgfpt::cli
