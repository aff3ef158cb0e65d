// Fuzzy systems from FLL / FIS files through fuzzylite 6 (docs/model.md §5.1): import, checks, our
// compilation of the Takagi–Sugeno systems we can evaluate, fuzzylite's Engine for the rest.
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include <fl/Headers.h>
#include <fmt/format.h>

#include <sgfpt/fuzzy_io/fuzzy_import.hpp>

namespace sgfpt::fuzzy_io {

namespace {

// fuzzylite's messages end with "\n{at ::function() [line:N]}": keep the message.
std::string message_of(const std::exception& e) {
  std::string m = e.what();
  const std::size_t at = m.find("\n{at ");
  if (at != std::string::npos) m.erase(at);
  while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back()))) m.pop_back();
  return m;
}

std::string plural(std::size_t n, const char* what) {
  return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
}

// One clone of the engine, evaluated for one approximator.
class EngineEvaluator final : public ScalarEvaluator {
 public:
  explicit EngineEvaluator(std::unique_ptr<fl::Engine> engine)
      : engine_(std::move(engine)), input_(engine_->getInputVariable(0)),
        output_(engine_->getOutputVariable(0)) {}
  double evaluate(double x) override {
    input_->setValue(x);
    try {
      engine_->process();
    } catch (const std::exception&) {
      return fl::nan;  // fuzzylite could not defuzzify: no value
    }
    return output_->getValue();
  }

 private:
  std::unique_ptr<fl::Engine> engine_;
  fl::InputVariable* input_;
  fl::OutputVariable* output_;
};

bool input_term(const fl::Term* t, InputTerm& out) {
  out.height = t->getHeight();
  if (const auto* tri = dynamic_cast<const fl::Triangle*>(t)) {
    out.shape = TermShape::triangle;
    out.p = {tri->getVertexA(), tri->getVertexB(), tri->getVertexC(), 0.0};
  } else if (const auto* tra = dynamic_cast<const fl::Trapezoid*>(t)) {
    out.shape = TermShape::trapezoid;
    out.p = {tra->getVertexA(), tra->getVertexB(), tra->getVertexC(), tra->getVertexD()};
  } else if (const auto* g = dynamic_cast<const fl::Gaussian*>(t)) {
    out.shape = TermShape::gaussian;
    out.p = {g->getMean(), g->getStandardDeviation(), 0.0, 0.0};
  } else if (const auto* b = dynamic_cast<const fl::Bell*>(t)) {
    out.shape = TermShape::bell;
    out.p = {b->getCenter(), b->getWidth(), b->getSlope(), 0.0};
  } else {
    return false;
  }
  return true;
}

bool output_term(const fl::Term* t, Consequent& out) {
  if (const auto* c = dynamic_cast<const fl::Constant*>(t)) {
    out.value = c->getValue();
    return true;
  }
  const auto* l = dynamic_cast<const fl::Linear*>(t);
  if (l == nullptr) return false;
  const std::vector<fl::scalar>& k = l->coefficients();  // with one input: k0 x + k_last
  out.linear = true;
  out.has_slope = !k.empty();
  out.slope = k.empty() ? 0.0 : k.front();
  out.has_offset = k.size() > 1;
  out.offset = k.size() > 1 ? k.back() : 0.0;
  return true;
}

// "if x is A then y is B [with w]": no hedges, no operators, one conclusion.
std::string compile_rule(const fl::Rule& rule, const fl::Engine& e, TakagiSugenoRule& out) {
  const fl::Expression* ex = rule.getAntecedent()->getExpression();
  if (ex == nullptr || ex->type() != fl::Expression::Proposition)
    return "antecedent is not a single proposition 'x is A'";
  const auto* p = static_cast<const fl::Proposition*>(ex);
  if (!p->hedges.empty()) return "antecedent has hedges";
  if (p->variable != e.getInputVariable(0)) return "antecedent is not about the input";
  if (!input_term(p->term, out.antecedent))
    return "input term '" + p->term->getName() + "' is a " + p->term->className() +
           " (compiled: Triangle, Trapezoid, Gaussian, Bell)";
  const std::vector<fl::Proposition*>& then = rule.getConsequent()->conclusions();
  if (then.size() != 1) return "consequent has " + plural(then.size(), "conclusion");
  if (!then.front()->hedges.empty()) return "consequent has hedges";
  if (!output_term(then.front()->term, out.consequent))
    return "output term '" + then.front()->term->getName() + "' is a " +
           then.front()->term->className() + " (compiled: Constant, Linear)";
  out.weight = rule.getWeight();
  return "";
}

std::string compile_into(const fl::Engine& e, TakagiSugenoSystem& ts) {
  const fl::InputVariable* in = e.getInputVariable(0);
  const fl::OutputVariable* out = e.getOutputVariable(0);
  if (!in->isEnabled() || !out->isEnabled()) return "a variable is disabled";
  if (out->isLockPreviousValue()) return "the output locks its previous value (a state)";
  const fl::Defuzzifier* d = out->getDefuzzifier();
  const auto* wd = dynamic_cast<const fl::WeightedDefuzzifier*>(d);
  const std::string name = d != nullptr ? d->className() : "none";
  if (wd == nullptr || (name != "WeightedAverage" && name != "WeightedSum"))
    return "defuzzifier " + name + " (compiled: WeightedAverage, WeightedSum)";
  if (wd->getType() != fl::WeightedDefuzzifier::Automatic &&
      wd->getType() != fl::WeightedDefuzzifier::TakagiSugeno)
    return "defuzzifier type " + wd->getTypeName() + " (compiled: TakagiSugeno, Automatic)";
  ts.input_range = {in->getMinimum(), in->getMaximum()};
  ts.lock_input = in->isLockValueInRange();
  ts.output_range = {out->getMinimum(), out->getMaximum()};
  ts.lock_output = out->isLockValueInRange();
  ts.default_value = out->getDefaultValue();
  ts.weighted_sum = name == "WeightedSum";
  ts.tolerance.eps = fl::fuzzylite::macheps();
  for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
    const fl::RuleBlock* block = e.getRuleBlock(b);
    if (!block->isEnabled()) continue;
    const fl::Activation* a = block->getActivation();
    if (a != nullptr && a->className() != "General")
      return "rule block activation " + a->className() + " (compiled: General)";
    for (const fl::Rule* rule : block->rules()) {
      if (!rule->isEnabled()) continue;
      TakagiSugenoRule r;
      const std::string why = compile_rule(*rule, e, r);
      if (!why.empty()) return "rule '" + rule->getText() + "': " + why;
      ts.rules.push_back(r);
    }
  }
  ts.prepare();
  return "";
}

// fuzzylite logs through FL_LOG on std::cout (e.g. a rule its importer cannot load, which it
// then keeps unloaded): turned off once, before the first import. Every such problem is found
// by check_engine instead.
void silence_fuzzylite() {
  static std::once_flag once;
  std::call_once(once, [] {
    fl::fuzzylite::setLogging(false);
    fl::fuzzylite::setDebugging(false);
  });
}

void poll(const std::atomic<bool>* stop) {
  if (stop != nullptr && stop->load(std::memory_order_relaxed))
    throw FuzzyLoadStopped("loading the fuzzy system stopped");
}

// Line numbers of the parts of a file, found the way fuzzylite's importers read it (fuzzylite
// reports none): 0 when not found. Indexed once, in one pass over the lines.
class SourceLines {
 public:
  SourceLines(const std::string& text, FuzzyFormat format, const std::atomic<bool>* stop)
      : fll_(format == FuzzyFormat::fll) {
    std::istringstream in(text);
    std::size_t number = 0;
    std::vector<Line> lines;
    for (std::string line; std::getline(in, line);) {
      if ((++number & 1023) == 0) poll(stop);
      if (fll_) line = line.substr(0, line.find('#'));
      const std::string t = trim(line);
      if (t.empty()) continue;
      const std::size_t sep = fll_ ? t.find(':') : t.find('=');
      lines.push_back({number, trim(t.substr(0, sep)),
                       sep == std::string::npos ? "" : trim(t.substr(sep + 1))});
    }
    // Rules: every "rule:" line (FLL), every line of a [Rules] section (FIS), over all blocks.
    bool in_rules = fll_;
    for (const Line& l : lines) {
      if (!fll_ && l.key.rfind('[', 0) == 0) in_rules = l.key.rfind("[Rules]", 0) == 0;
      else if (in_rules && (!fll_ || l.key == "rule")) rules_.push_back(l.number);
    }
    // Variable blocks: from the line that starts one to the next block's start; the first block
    // of each name (FLL) or header (FIS: [Input<index + 1>]) is the variable's.
    Block* current = nullptr;
    for (const Line& l : lines) {
      if (starts_block(l, fll_)) {
        current = nullptr;
        const std::string key = fll_ ? (l.key == "InputVariable"    ? "I " + fl::Op::validName(l.value)
                                        : l.key == "OutputVariable" ? "O " + fl::Op::validName(l.value)
                                                                    : std::string())
                                     : l.key;
        if (!key.empty() && blocks_.count(key) == 0) current = &blocks_[key];
        continue;
      }
      if (current == nullptr) continue;
      if (current->range == 0 && l.key == (fll_ ? "range" : "Range")) current->range = l.number;
      if (fll_ ? l.key == "term" : l.key.rfind("MF", 0) == 0) current->terms.push_back(l.number);
    }
  }
  // The variable's "range" / "Range" line.
  std::size_t range(bool input, std::size_t index, const std::string& name) const {
    const Block* b = block(input, index, name);
    return b ? b->range : 0;
  }
  // The line of the variable's term number `term`.
  std::size_t term(bool input, std::size_t index, const std::string& name, std::size_t term) const {
    const Block* b = block(input, index, name);
    return b && term < b->terms.size() ? b->terms[term] : 0;
  }
  // The line of rule number `rule`, counted over all rule blocks.
  std::size_t rule(std::size_t rule) const { return rule < rules_.size() ? rules_[rule] : 0; }

 private:
  struct Line {
    std::size_t number;
    std::string key, value;
  };
  struct Block {
    std::size_t range = 0;
    std::vector<std::size_t> terms;
  };
  static std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
  }
  static bool starts_block(const Line& l, bool fll) {
    return fll ? l.key == "InputVariable" || l.key == "OutputVariable" || l.key == "RuleBlock"
               : l.key.rfind('[', 0) == 0;
  }
  const Block* block(bool input, std::size_t index, const std::string& name) const {
    const std::string key = fll_ ? std::string(input ? "I " : "O ") + name
                                 : fmt::format("[{}{}]", input ? "Input" : "Output", index + 1);
    const auto it = blocks_.find(key);
    return it == blocks_.end() ? nullptr : &it->second;
  }
  bool fll_;
  std::vector<std::size_t> rules_;
  std::unordered_map<std::string, Block> blocks_;
};

std::string numbers_text(std::initializer_list<double> v) {
  std::string s;
  for (const double x : v) s += fmt::format("{}{}", s.empty() ? "" : " ", x);
  return s;
}

// Whether the term is one of the kinds whose parameters are plain numbers read here directly;
// then `finite` says that none is nan (as term->parameters() would print it) and `empty` that
// there are none.
bool numbers_are_finite(const fl::Term& t, bool& finite, bool& empty) {
  const auto all = [&](std::initializer_list<double> v) {
    finite = std::none_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
    empty = false;
    return true;
  };
  if (const auto* tri = dynamic_cast<const fl::Triangle*>(&t))
    return all({tri->getVertexA(), tri->getVertexB(), tri->getVertexC(), tri->getHeight()});
  if (const auto* c = dynamic_cast<const fl::Constant*>(&t)) return all({c->getValue()});
  if (const auto* l = dynamic_cast<const fl::Linear*>(&t)) {
    const std::vector<fl::scalar>& k = l->coefficients();
    finite = std::none_of(k.begin(), k.end(), [](double x) { return std::isnan(x); });
    empty = k.empty();
    return true;
  }
  return false;
}

// A term fuzzylite evaluates without complaint but not as its kind says: vertices out of
// order (it is then 0 or its height almost everywhere), a spread <= 0 (NaN at its centre, or a
// negative spread read as its absolute value), a Linear term with coefficients beyond one per
// input and a constant (fuzzylite ignores all but the last of the extra ones). "" when valid.
std::string invalid_shape(const fl::Term& t, std::size_t inputs) {
  if (const auto* tri = dynamic_cast<const fl::Triangle*>(&t)) {
    const double a = tri->getVertexA(), b = tri->getVertexB(), c = tri->getVertexC();
    if (!(a <= b && b <= c))
      return fmt::format("vertices {}; expected a <= b <= c", numbers_text({a, b, c}));
  } else if (const auto* tra = dynamic_cast<const fl::Trapezoid*>(&t)) {
    const double a = tra->getVertexA(), b = tra->getVertexB(), c = tra->getVertexC(),
                 d = tra->getVertexD();
    if (!(a <= b && b <= c && c <= d))
      return fmt::format("vertices {}; expected a <= b <= c <= d", numbers_text({a, b, c, d}));
  } else if (const auto* g = dynamic_cast<const fl::Gaussian*>(&t)) {
    if (!(g->getStandardDeviation() > 0))
      return fmt::format("standard deviation {}; expected a number > 0", g->getStandardDeviation());
  } else if (const auto* bell = dynamic_cast<const fl::Bell*>(&t)) {
    if (!(bell->getWidth() > 0))
      return fmt::format("width {}; expected a number > 0", bell->getWidth());
  } else if (const auto* l = dynamic_cast<const fl::Linear*>(&t)) {
    const std::vector<fl::scalar>& k = l->coefficients();
    if (k.size() > inputs + 1) {
      std::string list;
      for (const double x : k) list += fmt::format("{}{}", list.empty() ? "" : " ", x);
      return fmt::format("{} coefficients '{}'; expected at most {} (one per input variable and "
                         "a constant)", k.size(), list, inputs + 1);
    }
  }
  return "";
}

// What fuzzylite accepts silently but cannot evaluate: non-finite or empty ranges, terms
// without (finite) parameters or of an invalid shape, rules it could not load. One line per
// problem.
std::vector<std::string> check_engine(fl::Engine& e, const SourceLines& lines,
                                      const std::string& origin, const std::atomic<bool>* stop) {
  std::vector<std::string> problems;
  const auto add = [&](std::size_t line, const std::string& what) {
    problems.push_back(line > 0 ? fmt::format("{}:{}: {}", origin, line, what)
                                : fmt::format("'{}': {}", origin, what));
  };
  const auto variable = [&](const fl::Variable& v, bool input, std::size_t index) {
    const char* kind = input ? "input" : "output";
    const double lo = v.getMinimum(), hi = v.getMaximum();
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      add(lines.range(input, index, v.getName()),
          fmt::format("{} variable '{}' has range [{}, {}]; expected finite numbers lo < hi", kind,
                      v.getName(), fl::Op::str(lo), fl::Op::str(hi)));
    for (std::size_t t = 0; t < v.numberOfTerms(); ++t) {
      if ((t & 1023) == 0) poll(stop);
      const fl::Term* term = v.getTerm(t);
      // A missing parameter reads as nan (a Function's are a formula). The common kinds are
      // checked by their values, without formatting them.
      bool finite = true, empty = false;
      std::string parameters;
      if (!numbers_are_finite(*term, finite, empty)) {
        parameters = term->parameters();
        empty = parameters.empty();
        if (dynamic_cast<const fl::Function*>(term) == nullptr) {
          std::istringstream tokens(parameters);
          for (std::string token; tokens >> token;) finite = finite && token != "nan";
        }
      }
      const auto what = [&] {
        return fmt::format("term '{}' ({}) of {} variable '{}' has ", term->getName(),
                           term->className(), kind, v.getName());
      };
      if (empty || !finite) {
        parameters = term->parameters();
        add(lines.term(input, index, v.getName(), t),
            what() + (parameters.empty() ? std::string("no parameters; expected its parameters")
                                         : "parameters '" + parameters +
                                               "'; expected numbers (a missing one reads as nan)"));
      } else if (const std::string shape = invalid_shape(*term, e.numberOfInputVariables());
                 !shape.empty()) {
        add(lines.term(input, index, v.getName(), t), what() + shape);
      }
    }
  };
  for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i)
    variable(*e.getInputVariable(i), true, i);
  for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i)
    variable(*e.getOutputVariable(i), false, i);
  std::size_t number = 0;
  std::unique_ptr<RuleLoader> loader;  // over the whole engine, built at the first unloaded rule
  for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
    for (fl::Rule* rule : e.getRuleBlock(b)->rules()) {
      if ((number & 1023) == 0) poll(stop);
      const std::size_t line = lines.rule(number++);
      if (rule->isLoaded()) continue;
      std::string why = "fuzzylite could not load it";
      try {
        if (!loader) loader = std::make_unique<RuleLoader>(e);
        loader->load(*rule);  // again, for fuzzylite's reason
      } catch (const std::exception& ex) {
        why = "fuzzylite: " + message_of(ex);
      }
      if (!rule->isLoaded()) add(line, fmt::format("rule '{}' is invalid: {}", rule->getText(), why));
    }
  }
  return problems;
}

}  // namespace

std::optional<FuzzyFormat> fuzzy_format_of(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".fll") return FuzzyFormat::fll;
  if (ext == ".fis") return FuzzyFormat::fis;
  return std::nullopt;
}

const char* fuzzy_format_name(FuzzyFormat f) { return f == FuzzyFormat::fll ? "FLL" : "FIS"; }

std::optional<TakagiSugenoSystem> compile_takagi_sugeno(const fl::Engine& engine,
                                                        std::string& why_not) {
  TakagiSugenoSystem ts;
  why_not = compile_into(engine, ts);
  if (!why_not.empty()) return std::nullopt;
  return ts;
}

namespace {

// import_fuzzy_engine's work, its stop message without the origin.
std::unique_ptr<fl::Engine> checked_engine(const std::string& text, FuzzyFormat format,
                                           const std::string& origin,
                                           const std::atomic<bool>* stop) {
  silence_fuzzylite();
  std::unique_ptr<fl::Engine> e;
  try {
    e = import_engine(text, format, stop);
  } catch (const FuzzyLoadStopped&) {
    throw;
  } catch (const std::exception& ex) {
    throw FuzzyFileError(fmt::format("cannot parse '{}' as {}: fuzzylite: {}", origin,
                                     fuzzy_format_name(format), message_of(ex)));
  }
  const std::size_t ins = e->numberOfInputVariables(), outs = e->numberOfOutputVariables();
  if (ins != 1 || outs != 1) {
    throw FuzzyFileError(fmt::format(
        "'{}' has {} and {}; a fuzzy approximator needs exactly one input and one output",
        origin, plural(ins, "input variable"), plural(outs, "output variable")));
  }
  const std::vector<std::string> problems =
      check_engine(*e, SourceLines(text, format, stop), origin, stop);
  if (!problems.empty()) {
    std::string all;
    for (std::size_t i = 0; i < problems.size() && i < 10; ++i) all += (i ? "; " : "") + problems[i];
    if (problems.size() > 10) all += fmt::format("; and {} more", problems.size() - 10);
    throw FuzzyFileError(all);
  }
  std::string status;
  if (!e->isReady(&status)) {
    std::string s;  // fuzzylite lists problems as "- problem\n" lines
    std::istringstream lines(status);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("- ", 0) == 0) line.erase(0, 2);
      if (!line.empty()) s += (s.empty() ? "" : "; ") + line;
    }
    throw FuzzyFileError(fmt::format("the fuzzylite engine of '{}' is not ready: {}", origin, s));
  }
  return e;
}

}  // namespace

std::unique_ptr<fl::Engine> import_fuzzy_engine(const std::string& text, FuzzyFormat format,
                                                const std::string& origin,
                                                const std::atomic<bool>* stop) {
  try {
    return checked_engine(text, format, origin, stop);
  } catch (const FuzzyLoadStopped&) {
    throw FuzzyLoadStopped(fmt::format("reading '{}' stopped", origin));
  }
}

std::shared_ptr<const FuzzySystem> fuzzy_system_from_text(const std::string& text,
                                                          FuzzyFormat format,
                                                          const std::string& origin,
                                                          const std::atomic<bool>* stop) {
  std::shared_ptr<const fl::Engine> engine = import_fuzzy_engine(text, format, origin, stop);
  auto s = std::make_shared<FuzzySystem>();
  s->origin = origin;
  s->input_range = {engine->getInputVariable(0)->getMinimum(),
                    engine->getInputVariable(0)->getMaximum()};
  s->compiled = compile_takagi_sugeno(*engine, s->not_compiled_because);
  if (!s->compiled) {
    auto lock = std::make_shared<std::mutex>();
    s->make_evaluator = [engine, lock]() -> std::unique_ptr<ScalarEvaluator> {
      const std::lock_guard<std::mutex> guard(*lock);  // cloning reads the shared prototype
      return std::make_unique<EngineEvaluator>(clone_engine(*engine));
    };
  }
  return s;
}

}  // namespace sgfpt::fuzzy_io
