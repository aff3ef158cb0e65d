// `sgfpt schema`: the descriptor reference in Markdown for the kinds registered in this program,
// then the tune descriptor's (docs/descriptor.md is this command's output for the built-in
// kinds; a program linking more kinds documents them too).
#include <iostream>

#include "command.hpp"
#include <sgfpt/tune/tune_doc.hpp>

namespace sgfpt::cli {
namespace {

const Registrar schema_command{{.order = 25,
                              .name = "schema",
                              .description = "print the descriptor reference (every key, type, default and "
                               "range, every registered kind; the tune descriptor's keys) as Markdown",
                              .configure = [](CLI::App&) -> std::function<int()> {
  return [] {
    std::cout << tune::schema_reference() << std::flush;
    return kExitOk;
  };
}}};

}  // namespace
}  // namespace sgfpt::cli
