// fuzzylite's importers and Engine copy in linear time (fuzzy_import.hpp). The importers' two
// rule-reading methods are sgfpt's own, written from the FLL and FIS formats and from what
// fuzzylite's importers do (the same blocks, rule texts and messages; test_fuzzy_import
// compares them case by case); they load each rule by RuleLoader and poll the stop flag.
#include <sgfpt/fuzzy_io/fuzzy_import.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fl/Headers.h>

namespace sgfpt::fuzzy_io {

namespace {

void poll(const std::atomic<bool>* stop) {
  if (stop != nullptr && stop->load(std::memory_order_relaxed))
    throw FuzzyLoadStopped("loading the fuzzy system stopped");
}

// Whitespace as `std::istream >> std::string` splits in the classic locale.
void split_words(const std::string& text, std::vector<std::string>& out) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    while (i < n && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t begin = i;
    while (i < n && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > begin) out.emplace_back(text, begin, i - begin);
  }
}

// The strings Function::space() surrounds with blanks: parentheses, commas and every operator
// but "and" and "or" (fuzzylite 6: one character each, so a split at those characters is the
// same; otherwise space() itself is called).
struct Spacing {
  bool single = true;
  bool at[256] = {};
};

const Spacing& spacing() {
  static const Spacing s = [] {
    Spacing r;
    std::vector<std::string> strings{"(", ")", ","};
    for (const std::string& op : fl::FactoryManager::instance()->function()->availableOperators())
      if (op != fl::Rule::andKeyword() && op != fl::Rule::orKeyword()) strings.push_back(op);
    for (const std::string& x : strings) {
      if (x.size() == 1) r.at[static_cast<unsigned char>(x[0])] = true;
      else r.single = false;
    }
    return r;
  }();
  return s;
}

// The words of Function::space(text), split at whitespace as `>>` splits.
void split_spaced(const std::string& text, const fl::Function& function,
                  std::vector<std::string>& out) {
  const Spacing& sp = spacing();
  if (!sp.single) return split_words(function.space(text), out);
  std::size_t begin = 0;
  const auto flush = [&](std::size_t end) {
    if (end > begin) out.emplace_back(text, begin, end - begin);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) {
      flush(i);
      begin = i + 1;
    } else if (sp.at[c]) {
      flush(i);
      out.emplace_back(1, text[i]);
      begin = i + 1;
    }
  }
  flush(text.size());
}

}  // namespace

struct RuleLoader::State {
  struct Indexed {
    fl::Variable* real = nullptr;
    std::unique_ptr<fl::Variable> stand_in;
    std::unordered_map<std::string, fl::Term*> terms;  // the first term of each name
    bool used = false;                                 // in the rule being loaded
  };
  const fl::Engine& engine;
  std::vector<Indexed> inputs, outputs;
  std::unordered_map<std::string, std::size_t> input_named, output_named;  // first of each name
  fl::Engine stand_in_engine;
  std::vector<Indexed*> used;
  std::vector<std::string> tokens;
  fl::Function function;  // its space() splits an antecedent as Antecedent::load does

  explicit State(const fl::Engine& e) : engine(e) {}

  template <class V>
  static void index(std::vector<Indexed>& list, std::unordered_map<std::string, std::size_t>& named,
                    V* real) {
    Indexed v;
    v.real = real;
    v.stand_in = std::make_unique<V>(real->getName());
    for (fl::Term* t : real->terms()) v.terms.emplace(t->getName(), t);
    named.emplace(real->getName(), list.size());
    list.push_back(std::move(v));
  }

  void use(Indexed& v, bool input) {
    if (v.used) return;
    v.used = true;
    used.push_back(&v);
    if (input) stand_in_engine.addInputVariable(static_cast<fl::InputVariable*>(v.stand_in.get()));
    else stand_in_engine.addOutputVariable(static_cast<fl::OutputVariable*>(v.stand_in.get()));
    for (const std::string& t : tokens) {
      const auto it = v.terms.find(t);
      if (it != v.terms.end()) v.stand_in->terms().push_back(it->second);
    }
  }

  // The stand-ins own nothing: their lists are emptied, never deleted.
  void release() {
    for (Indexed* v : used) {
      v->stand_in->terms().clear();
      v->used = false;
    }
    used.clear();
    stand_in_engine.inputVariables().clear();
    stand_in_engine.outputVariables().clear();
  }

  fl::Variable* real_of(fl::Variable* stand_in) const {
    for (const Indexed* v : used)
      if (v->stand_in.get() == stand_in) return v->real;
    return stand_in;
  }

  void remap(fl::Rule& rule) const {
    std::vector<fl::Expression*> todo{rule.getAntecedent()->getExpression()};
    while (!todo.empty()) {  // no recursion: an antecedent may chain many operators
      fl::Expression* e = todo.back();
      todo.pop_back();
      if (e == nullptr) continue;
      if (e->type() == fl::Expression::Proposition) {
        auto* p = static_cast<fl::Proposition*>(e);
        p->variable = real_of(p->variable);
      } else if (e->type() == fl::Expression::Operator) {
        const auto* o = static_cast<const fl::Operator*>(e);
        todo.push_back(o->left);
        todo.push_back(o->right);
      }
    }
    for (fl::Proposition* p : rule.getConsequent()->conclusions()) p->variable = real_of(p->variable);
  }

  // A token that Function::toPostfix keeps in place and that no parser state takes for a
  // keyword, hedge, function or operator: a plain name.
  bool plain(const std::string& token) const {
    if (token == fl::Rule::thenKeyword() || token == fl::Rule::withKeyword() ||
        fl::FactoryManager::instance()->hedge()->hasConstructor(token) ||
        fl::FactoryManager::instance()->function()->getObject(token) != nullptr)
      return false;
    const Spacing& sp = spacing();
    return sp.single && std::none_of(token.begin(), token.end(), [&](char c) {
             return sp.at[static_cast<unsigned char>(c)];
           });
  }

  // "if x is a then y is b [with w]", x an input and y an output (the first of their names), a
  // and b their terms, every name plain: what Rule::load builds, without its streams. False
  // (nothing changed) for any other rule, which then takes the general way.
  bool load_simple(fl::Rule& rule, const std::vector<std::string>& w) {
    if (!(w.size() == 8 || (w.size() == 10 && w[8] == fl::Rule::withKeyword())) ||
        w[0] != fl::Rule::ifKeyword() || w[2] != fl::Rule::isKeyword() ||
        w[4] != fl::Rule::thenKeyword() || w[6] != fl::Rule::isKeyword())
      return false;
    for (const std::size_t i : {1, 3, 5, 7})
      if (!plain(w[i])) return false;
    const auto in = input_named.find(w[1]);
    const auto out = output_named.find(w[5]);
    if (in == input_named.end() || out == output_named.end()) return false;
    const Indexed &x = inputs[in->second], &y = outputs[out->second];
    const auto a = x.terms.find(w[3]);
    const auto b = y.terms.find(w[7]);
    if (a == x.terms.end() || b == y.terms.end()) return false;
    fl::scalar weight = 1.0;
    if (w.size() == 10) {
      try {
        weight = fl::Op::toScalar(w[9]);
      } catch (const std::exception&) {
        return false;  // the general way throws fuzzylite's message
      }
    }
    rule.deactivate();
    rule.setEnabled(true);
    auto if_part = std::make_unique<fl::Proposition>();
    if_part->variable = x.real;
    if_part->term = a->second;
    auto then_part = std::make_unique<fl::Proposition>();
    then_part->variable = y.real;
    then_part->term = b->second;
    rule.getAntecedent()->unload();
    rule.getAntecedent()->setText(w[1] + " " + w[2] + " " + w[3] + " ");
    rule.getAntecedent()->setExpression(if_part.release());
    rule.getConsequent()->unload();
    rule.getConsequent()->setText(w[5] + " " + w[6] + " " + w[7] + " ");
    rule.getConsequent()->conclusions().push_back(then_part.release());
    rule.setWeight(weight);
    return true;
  }

  void load(fl::Rule& rule) {
    const std::string text = rule.getText();
    const std::string body = text.substr(0, text.find_first_of('#'));
    tokens.clear();
    split_words(body, tokens);
    if (load_simple(rule, tokens)) return;
    // Every token fuzzylite's parsers can look up: the rule's words (the consequent's tokens)
    // and the words of the spaced text (the antecedent's, split at operators and parentheses).
    split_spaced(body, function, tokens);
    std::sort(tokens.begin(), tokens.end());
    tokens.erase(std::unique(tokens.begin(), tokens.end()), tokens.end());
    for (const std::string& t : tokens) {
      if (const auto it = input_named.find(t); it != input_named.end()) use(inputs[it->second], true);
      if (const auto it = output_named.find(t); it != output_named.end()) use(outputs[it->second], false);
    }
    try {
      rule.load(&stand_in_engine);
    } catch (...) {
      release();
      throw;
    }
    remap(rule);
    release();
  }
};

RuleLoader::RuleLoader(const fl::Engine& engine) : s_(std::make_unique<State>(engine)) { sync(); }

RuleLoader::~RuleLoader() = default;

void RuleLoader::sync() {
  for (std::size_t i = s_->inputs.size(); i < s_->engine.numberOfInputVariables(); ++i)
    State::index(s_->inputs, s_->input_named, s_->engine.getInputVariable(i));
  for (std::size_t i = s_->outputs.size(); i < s_->engine.numberOfOutputVariables(); ++i)
    State::index(s_->outputs, s_->output_named, s_->engine.getOutputVariable(i));
}

void RuleLoader::load(fl::Rule& rule) { s_->load(rule); }

namespace {

// One RuleLoader per import, over the engine being built (fuzzylite loads a block's rules
// against the variables read before it).
class Loaders {
 public:
  explicit Loaders(const std::atomic<bool>* stop) : stop_(stop) {}
  RuleLoader& at(const fl::Engine* engine) const {
    if (!loader_ || engine_ != engine) {
      loader_ = std::make_unique<RuleLoader>(*engine);
      engine_ = engine;
    }
    loader_->sync();
    return *loader_;
  }
  void poll() const { fuzzy_io::poll(stop_); }

 private:
  const std::atomic<bool>* stop_;
  mutable std::unique_ptr<RuleLoader> loader_;
  mutable const fl::Engine* engine_ = nullptr;
};

// The lines of a section as the importers hand it over (joined by '\n').
template <class F>
void for_each_line(const std::string& text, F&& f) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    f(text.substr(begin, end - begin));
    begin = end + 1;
  }
}

// A rule that does not load stays in its block, unloaded, as fuzzylite's importers leave it
// (sgfpt's checks then name it); only an error of the file's layout stops the import.
void add_rule(fl::RuleBlock& block, const std::string& text, RuleLoader& loader) {
  auto rule = std::make_unique<fl::Rule>(text);
  try {
    loader.load(*rule);
  } catch (const std::exception&) {
  }
  block.addRule(rule.release());
}

class FllImporter final : public fl::FllImporter {
 public:
  explicit FllImporter(const std::atomic<bool>* stop) : loaders_(stop) {}

 protected:
  fl::Term* parseTerm(const std::string& text, fl::Engine* engine) const override {
    loaders_.poll();
    return fl::FllImporter::parseTerm(text, engine);
  }

  // An FLL "RuleBlock:" section (fuzzylite.com/fll-fld). fromString hands it over as
  // "key:value" lines, trimmed and without comments, the first one "RuleBlock:name".
  void processRuleBlock(const std::string& block, fl::Engine* engine) const override {
    auto rule_block = std::make_unique<fl::RuleBlock>();
    RuleLoader& loader = loaders_.at(engine);  // the variables declared before this block
    for_each_line(block, [&](const std::string& line) {
      loaders_.poll();
      const auto [key, value] = parseKeyValue(line, ':');
      if (key == "rule") return add_rule(*rule_block, value, loader);
      const auto setting = block_settings().find(key);
      if (setting == block_settings().end())
        throw fl::Exception("[import error] key <" + key + "> not recognized in pair <" + key +
                                ":" + value + ">",
                            FL_AT);
      setting->second(*this, *rule_block, value);
    });
    // A block whose activation is absent or "none" activates every rule (General).
    if (rule_block->getActivation() == nullptr) rule_block->setActivation(new fl::General);
    engine->addRuleBlock(rule_block.release());
  }

 private:
  using Setting = void (*)(const FllImporter&, fl::RuleBlock&, const std::string& value);

  // The keys of a rule block but "rule", each with what it sets; a key given twice, the last.
  static const std::unordered_map<std::string, Setting>& block_settings() {
    static const std::unordered_map<std::string, Setting> settings{
        {"RuleBlock", [](const FllImporter&, fl::RuleBlock& b, const std::string& v) { b.setName(v); }},
        {"description",
         [](const FllImporter&, fl::RuleBlock& b, const std::string& v) { b.setDescription(v); }},
        {"enabled", [](const FllImporter& self, fl::RuleBlock& b, const std::string& v) {
           b.setEnabled(self.parseBoolean(v));
         }},
        {"conjunction", [](const FllImporter& self, fl::RuleBlock& b, const std::string& v) {
           b.setConjunction(self.parseTNorm(v));
         }},
        {"disjunction", [](const FllImporter& self, fl::RuleBlock& b, const std::string& v) {
           b.setDisjunction(self.parseSNorm(v));
         }},
        {"implication", [](const FllImporter& self, fl::RuleBlock& b, const std::string& v) {
           b.setImplication(self.parseTNorm(v));
         }},
        // fuzzylite 5 called the implication "activation": a value that names a t-norm is one
        // (the t-norm factory also knows "", so an empty value clears the implication).
        {"activation", [](const FllImporter& self, fl::RuleBlock& b, const std::string& v) {
           if (fl::FactoryManager::instance()->tnorm()->hasConstructor(v))
             b.setImplication(self.parseTNorm(v));
           else
             b.setActivation(self.parseActivation(v));
         }},
    };
    return settings;
  }

  Loaders loaders_;
};

class FisImporter final : public fl::FisImporter {
 public:
  explicit FisImporter(const std::atomic<bool>* stop) : loaders_(stop) {}

 protected:
  fl::Term* parseTerm(const std::string& text, const fl::Engine* engine) const override {
    loaders_.poll();
    return fl::FisImporter::parseTerm(text, engine);
  }

  // A FIS [Rules] section: its header line, then one rule a line. The block gets its
  // operators from [System] in fromString, after every section.
  void importRules(const std::string& section, fl::Engine* engine) const override {
    auto rule_block = std::make_unique<fl::RuleBlock>();
    RuleLoader& loader = loaders_.at(engine);  // the variables declared before this section
    bool header = true;
    for_each_line(section, [&](const std::string& line) {
      if (std::exchange(header, false)) return;
      loaders_.poll();
      add_rule(*rule_block, rule_text(line, *engine), loader);
    });
    engine->addRuleBlock(rule_block.release());
  }

 private:
  // The parts of a rule line "i1 i2 ..., o1 o2 ... (w) : c" (MATLAB's Fuzzy Logic Toolbox):
  // a code per input and per output (the term's index from 1; 0 none; negative "not"; a
  // fraction a hedge), the weight and the connector (1 and, 2 or).
  struct RuleLine {
    std::vector<std::string> inputs, outputs;
    std::string weight, connector;
  };

  static fl::Exception pattern_error(const std::string& line) {
    return fl::Exception("[syntax error] expected rule to match pattern <'i '+, 'o '+ (w) : '1|2'>, "
                         "but found instead <" + line + ">",
                         FL_AT);
  }

  // Splits at one ',' and then one ':' (empty pieces do not count) and the lists at blanks.
  // The weight is the last word of the outputs' list, whatever its parentheses; a list without
  // any word has none (std::out_of_range, as fuzzylite reports it).
  static RuleLine split_rule_line(const std::string& line) {
    const std::vector<std::string> io = fl::Op::split(line, ",");
    if (io.size() != 2) throw pattern_error(line);
    const std::vector<std::string> out_connector = fl::Op::split(io[1], ":");
    if (out_connector.size() != 2) throw pattern_error(line);
    RuleLine r{fl::Op::split(io[0], " "), fl::Op::split(out_connector[0], " "), "",
               fl::Op::trim(out_connector[1])};
    r.weight = r.outputs.at(r.outputs.size() - 1);
    r.outputs.pop_back();
    std::erase_if(r.weight, [](char c) { return c == '(' || c == ')'; });
    return r;
  }

  static void expect_count(std::size_t expected, std::size_t found, const char* what,
                           const std::string& line) {
    if (expected != found)
      throw fl::Exception("[syntax error] expected <" + std::to_string(expected) + "> " + what +
                              " variables, but found <" + std::to_string(found) + "> " + what +
                              " variables in rule <" + line + ">",
                          FL_AT);
  }

  // "x is [hedges] term" for each code but 0 (within fuzzylite's tolerance), in order.
  template <class GetVariable>
  std::vector<std::string> propositions(const std::vector<std::string>& codes,
                                        GetVariable variable) const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const fl::scalar code = fl::Op::toScalar(codes[i]);
      if (fl::Op::isEq(code, 0.0)) continue;
      fl::Variable* v = variable(i);
      out.push_back(v->getName() + " " + fl::Rule::isKeyword() + " " + translateProposition(code, v));
    }
    return out;
  }

  static std::string joined(const std::vector<std::string>& parts, const std::string& keyword) {
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) s += (i == 0 ? "" : " " + keyword + " ") + parts[i];
    return s;
  }

  // The FLL text of a rule line; its errors in the order fuzzylite finds them: the shape, the
  // counts, each code, the connector (needed only to join two propositions), the weight.
  std::string rule_text(const std::string& line, const fl::Engine& engine) const {
    const RuleLine r = split_rule_line(line);
    expect_count(engine.numberOfInputVariables(), r.inputs.size(), "input", line);
    expect_count(engine.numberOfOutputVariables(), r.outputs.size(), "output", line);
    const std::vector<std::string> if_part =
        propositions(r.inputs, [&](std::size_t i) { return engine.getInputVariable(i); });
    const std::vector<std::string> then_part =
        propositions(r.outputs, [&](std::size_t i) { return engine.getOutputVariable(i); });
    std::string connector = fl::Rule::andKeyword();
    if (if_part.size() > 1) {
      if (r.connector == "2") connector = fl::Rule::orKeyword();
      else if (r.connector != "1")
        throw fl::Exception("[syntax error] connector <" + r.connector + "> not recognized", FL_AT);
    }
    const fl::scalar weight = fl::Op::toScalar(r.weight);
    std::string text = fl::Rule::ifKeyword() + " " + joined(if_part, connector) + " " +
                       fl::Rule::thenKeyword() + " " + joined(then_part, fl::Rule::andKeyword());
    // The weight as FLL writes it (fuzzylite's decimals), so the rule loads that rounded value.
    if (!fl::Op::isEq(weight, 1.0)) text += " " + fl::Rule::withKeyword() + " " + fl::Op::str(weight);
    return text;
  }

  Loaders loaders_;
};

}  // namespace

std::unique_ptr<fl::Engine> import_engine(const std::string& text, FuzzyFormat format,
                                          const std::atomic<bool>* stop) {
  if (format == FuzzyFormat::fll) return std::unique_ptr<fl::Engine>(FllImporter(stop).fromString(text));
  return std::unique_ptr<fl::Engine>(FisImporter(stop).fromString(text));
}

std::unique_ptr<fl::Engine> clone_engine(const fl::Engine& e, const std::atomic<bool>* stop) {
  // What fl::Engine's copy holds, built through its public API, the rules loaded by RuleLoader.
  auto c = std::make_unique<fl::Engine>(e.getName());
  c->setDescription(e.getDescription());
  for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i)
    c->addInputVariable(new fl::InputVariable(*e.getInputVariable(i)));
  for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i)
    c->addOutputVariable(new fl::OutputVariable(*e.getOutputVariable(i)));
  // Terms that read the engine (Linear, Function) point at the copy, once all its variables are in.
  for (fl::Variable* v : c->variables())
    for (std::size_t t = 0; t < v->numberOfTerms(); ++t) v->getTerm(t)->updateReference(c.get());
  RuleLoader loader(*c);
  for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
    auto block = std::make_unique<fl::RuleBlock>(*e.getRuleBlock(b));  // its rules unloaded
    for (fl::Rule* rule : block->rules()) {
      poll(stop);
      try {
        loader.load(*rule);
      } catch (const std::exception&) {
        // the rule stays unloaded, as in fuzzylite's copy
      }
    }
    c->addRuleBlock(block.release());
  }
  return c;
}

}  // namespace sgfpt::fuzzy_io
