// `sgfpt fuzzy eval`'s evaluation and fuzzylite's datasets (docs/model.md §5.1).
#include <sgfpt/fuzzy_io/fuzzy_eval.hpp>

#include <charconv>
#include <cmath>
#include <memory>
#include <sstream>

#include <fl/Headers.h>
#include <fmt/format.h>

namespace sgfpt::fuzzy_io {

namespace {

bool parse_number(const std::string& token, double& out) {
  if (token == "nan" || token == "-nan") {
    out = std::nan("");
    return true;
  }
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

std::vector<DatasetRow> parse_dataset(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::vector<DatasetRow> rows;
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream tokens(line);
    std::string a, b;
    if (!(tokens >> a)) continue;  // blank line
    if (number == 1) continue;     // the variables' names
    DatasetRow r{};
    if (!(tokens >> b) || !parse_number(a, r.x) || !parse_number(b, r.y))
      throw FuzzyFileError(fmt::format("{}:{}: expected an input and an output value, got '{}'",
                                       origin, number, line));
    rows.push_back(r);
  }
  if (rows.empty())
    throw FuzzyFileError(fmt::format("dataset '{}' has no rows; expected a header line, then "
                                     "'input output' rows", origin));
  return rows;
}

std::string automatic_path(const std::string& text, FuzzyFormat format, const std::string& origin,
                           const std::atomic<bool>* stop) {
  return fuzzy_system_from_text(text, format, origin, stop)->compiled ? "compiled" : "fuzzylite";
}

std::function<double(double)> fuzzy_evaluator(const std::string& text, FuzzyFormat format,
                                              const std::string& origin, EvalPath path,
                                              const std::atomic<bool>* stop) {
  // The descriptor's own loading first: same validation, same choice of path.
  std::shared_ptr<const FuzzySystem> s = fuzzy_system_from_text(text, format, origin, stop);
  if (path == EvalPath::compiled && !s->compiled)
    throw FuzzyFileError(fmt::format("'{}' does not compile ({}); use --engine fuzzylite",
                                     origin, s->not_compiled_because));
  if (s->compiled && path != EvalPath::fuzzylite)
    return [s](double x) { return (*s->compiled)(x); };
  if (!s->compiled) {
    std::shared_ptr<ScalarEvaluator> e = s->make_evaluator();
    return [e](double x) { return e->evaluate(x); };
  }
  // Forced Engine path of a compiled system: evaluated as the Engine path evaluates (fuzzy_file.cpp).
  std::shared_ptr<fl::Engine> engine = import_fuzzy_engine(text, format, origin, stop);
  return [engine](double x) {
    engine->getInputVariable(0)->setValue(x);
    try {
      engine->process();
    } catch (const std::exception&) {
      return static_cast<double>(fl::nan);
    }
    return static_cast<double>(engine->getOutputVariable(0)->getValue());
  };
}

std::string shortest(double y) {
  if (std::isnan(y)) return "nan";
  if (std::isinf(y)) return y > 0 ? "inf" : "-inf";
  return fmt::format("{}", y);
}

}  // namespace sgfpt::fuzzy_io
