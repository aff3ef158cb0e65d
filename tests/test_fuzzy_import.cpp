// Issue 33 (M4): sgfpt's linear-time import of fuzzy files (fuzzy_io/fuzzy_import.hpp) gives
// exactly fuzzylite's engine: the same variables, terms and rule blocks, every rule loaded or
// unloaded as fuzzylite leaves it, its propositions on the same variables, terms and hedges, and
// the same exceptions. Compared on every file of Debian's fuzzylite examples, the project's own
// and texts made to reach each branch of fuzzylite's rule parsers; Engine copies likewise.
#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fl/Headers.h>
#include <fmt/format.h>

#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/fuzzy_io/fuzzy_import.hpp>
#include <sgfpt/io/model_files.hpp>

namespace {

namespace fs = std::filesystem;
using namespace sgfpt;
using fuzzy_io::FuzzyFormat;

// fuzzylite's messages end with "\n{at file::function() [line:N]}", the place in the source
// that threw (in fuzzy_import.cpp for the messages of its own two methods): compared without it.
std::string message(const std::exception& e) {
  const std::string m = e.what();
  return m.substr(0, m.find("\n{at "));
}

std::string variable_id(const fl::Engine& e, const fl::Variable* v) {
  for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i)
    if (e.getInputVariable(i) == v) return fmt::format("in{}", i);
  for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i)
    if (e.getOutputVariable(i) == v) return fmt::format("out{}", i);
  return v == nullptr ? "null" : "FOREIGN";  // a stand-in left behind would show here
}

std::string proposition(const fl::Engine& e, const fl::Proposition& p) {
  std::string s = variable_id(e, p.variable) + " is";
  for (const fl::Hedge* h : p.hedges) s += " " + h->name();
  std::string term = p.term == nullptr ? "null" : "FOREIGN";
  if (p.variable != nullptr)
    for (std::size_t t = 0; t < p.variable->numberOfTerms(); ++t)
      if (p.variable->getTerm(t) == p.term) term = fmt::format("t{}", t);
  return s + " " + term;
}

std::string expression(const fl::Engine& e, const fl::Expression* x) {
  if (x == nullptr) return "null";
  if (x->type() == fl::Expression::Proposition)
    return proposition(e, *static_cast<const fl::Proposition*>(x));
  const auto* o = static_cast<const fl::Operator*>(x);
  return "(" + expression(e, o->left) + " " + o->name + " " + expression(e, o->right) + ")";
}

// Everything of the engine that loading decides, pointers written as indices.
std::string describe(const fl::Engine& e) {
  std::string s = fl::FllExporter().toString(&e);
  for (std::size_t b = 0; b < e.numberOfRuleBlocks(); ++b) {
    const fl::RuleBlock* block = e.getRuleBlock(b);
    for (std::size_t r = 0; r < block->numberOfRules(); ++r) {
      const fl::Rule* rule = block->getRule(r);
      s += fmt::format("\nblock {} rule {}: [{}] loaded {} enabled {} weight {} antecedent [{}] "
                       "consequent [{}]", b, r, rule->getText(), rule->isLoaded(), rule->isEnabled(),
                       fl::Op::str(rule->getWeight(), 17), rule->getAntecedent()->getText(),
                       rule->getConsequent()->getText());
      if (!rule->isLoaded()) continue;
      s += " if " + expression(e, rule->getAntecedent()->getExpression()) + " then";
      for (const fl::Proposition* p : rule->getConsequent()->conclusions()) s += " " + proposition(e, *p);
    }
  }
  return s;
}

// fuzzylite's import and ours of `text`: the same description or the same exception; then the
// same for their copies (fl::Engine::clone against clone_engine).
void expect_same_import(const std::string& text, FuzzyFormat format, const std::string& name) {
  SCOPED_TRACE(name);
  fl::fuzzylite::setLogging(false);
  std::unique_ptr<fl::Engine> theirs, ours;
  std::string their_error = "(none)", our_error = "(none)";
  try {
    theirs.reset(format == FuzzyFormat::fll ? fl::FllImporter().fromString(text)
                                            : fl::FisImporter().fromString(text));
  } catch (const std::exception& e) {
    their_error = message(e);
  }
  try {
    ours = fuzzy_io::import_engine(text, format);
  } catch (const std::exception& e) {
    our_error = message(e);
  }
  ASSERT_EQ(our_error, their_error);
  if (!theirs) return;
  const std::string expected = describe(*theirs);
  EXPECT_EQ(describe(*ours), expected);
  const std::unique_ptr<fl::Engine> their_copy(theirs->clone());
  EXPECT_EQ(describe(*fuzzy_io::clone_engine(*theirs)), describe(*their_copy));
  EXPECT_EQ(describe(*fuzzy_io::clone_engine(*ours)), describe(*their_copy));
}

std::vector<fs::path> fuzzy_files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && fuzzy_io::fuzzy_format_of(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzyImport, EqualsFuzzylitesOnEveryExampleFile) {
  std::vector<fs::path> files = fuzzy_files_under("/usr/share/doc/fuzzylite/examples");
  if (files.empty()) std::cout << "fuzzylite's examples are not installed: only sgfpt's own files\n";
  for (const char* dir : {"/tests/data/fuzzy", "/experiments/fuzzy"})
    for (const fs::path& f : fuzzy_files_under(std::string(SGFPT_SOURCE_DIR) + dir)) files.push_back(f);
  ASSERT_GT(files.size(), 5u);
  for (const fs::path& f : files) {
    const io::FuzzyFileText t = io::read_fuzzy_file(f);
    expect_same_import(t.text, t.format, f.string());
  }
}

// FLL around a rule block: input x (terms a, b, very, sin, and a second a), output y (terms c,
// d), and a second output z declared after the rules.
std::string fll_with_rules(const std::vector<std::string>& rules, const std::string& block_keys = "") {
  std::string s = "Engine: e\nInputVariable: x\n  range: -1 1\n  term: a Triangle -1 0 1\n"
                  "  term: b Triangle 0 1 2\n  term: very Triangle -1 -0.5 0\n"
                  "  term: sin Triangle -1 0 1\n  term: a Triangle -2 -1 0\n"
                  "OutputVariable: y\n  range: -1 1\n  defuzzifier: WeightedAverage TakagiSugeno\n"
                  "  term: c Constant 1\n  term: d Linear 2 3\n"
                  "RuleBlock: r\n  conjunction: Minimum\n  disjunction: Maximum\n  activation: General\n" +
                  block_keys;
  for (const std::string& r : rules) s += "  rule: " + r + "\n";
  return s + "OutputVariable: z\n  range: 0 1\n  term: c Constant 2\n";
}

TEST(FuzzyImport, EqualsFuzzylitesOnEveryKindOfFllRule) {
  const std::vector<std::string> rules = {
      "if x is a then y is c",                 // the first of two terms named a
      "if x is b then y is d with 0.5",        // a weight
      "if x is very b then y is c",            // a hedge
      "if x is very very then y is c",         // "very" as a hedge, then as a term
      "if x is very then y is c",              // a hedge with no term after it
      "if x is not a and x is somewhat b then y is c",
      "if (x is a or x is b) and x is seldom a then y is c and y is d",
      "if x is any then y is c",
      "if x is sin then y is c",               // a term named like a function
      "if x is a then z is c",                 // z comes after the rule block
      "if y is c then y is d",                 // an output in the antecedent
      "if x is e then y is c",                 // no such term
      "if x is a then y is e",                 // no such output term
      "if x is a y is c",                      // no "then"
      "if x is a then y is c with",            // no weight
      "if x is a then y is c with w",          // a weight that is no number
      "if x is a then y is c with 1 2",        // a token after the weight
      "when x is a then y is c",
      "if x is a and then y is c",
      "if x a then y is c",
      "if x is a then",
      "if x is a then y c",
      "if x is a then y is c and",
      "if\tx is a\tthen  y   is c # a comment",
      "if x is a then y is c and y is c",
      "if x is (a) then y is c",
      "if x is a+b then y is c",
      "if not x is a then y is c",
      "",
  };
  for (const std::string& r : rules) {
    expect_same_import(fll_with_rules({r}), FuzzyFormat::fll, "rule [" + r + "]");
  }
  expect_same_import(fll_with_rules(rules), FuzzyFormat::fll, "all rules in one block");
  expect_same_import(fll_with_rules(rules, "  activation: Minimum\n"), FuzzyFormat::fll,
                     "fuzzylite 5's activation key");
  // Two rule blocks, the second after z; variables named like keywords and hedges.
  expect_same_import(fll_with_rules({"if x is a then y is c"}) +
                         "RuleBlock: s\n  rule: if x is b then z is c\n  rule: if x is a then y is d\n",
                     FuzzyFormat::fll, "two rule blocks");
  expect_same_import("Engine: k\nInputVariable: very\n  range: 0 1\n  term: is Triangle 0 0.5 1\n"
                     "InputVariable: and\n  range: 0 1\n  term: x Triangle 0 0.5 1\n"
                     "OutputVariable: then\n  range: 0 1\n  term: if Constant 1\n"
                     "RuleBlock:\n  conjunction: Minimum\n"
                     "  rule: if very is is and and is x then then is if\n"
                     "  rule: if and is x then then is if\n",
                     FuzzyFormat::fll, "names that are keywords");
  expect_same_import("Engine: k2\nInputVariable: is\n  range: 0 1\n  term: is Triangle 0 0.5 1\n"
                     "InputVariable: max\n  range: 0 1\n  term: a Triangle 0 0.5 1\n"
                     "OutputVariable: if\n  range: 0 1\n  term: is Constant 1\n  term: sin Constant 2\n"
                     "RuleBlock:\n  rule: if is is is then if is is\n"
                     "  rule: if is is is then if is is with 0.25\n  rule: if max is a then if is is\n"
                     "  rule: if is is is then if is sin\n  rule: if is is is then if is is with 0.5x\n"
                     "  rule: if is is is then if is is with nan\n",
                     FuzzyFormat::fll, "simple rules of unusual names");
  expect_same_import("Engine: d\nInputVariable: x\n  range: 0 1\n  term: a Triangle 0 0.5 1\n"
                     "InputVariable: x\n  range: 0 2\n  term: b Triangle 0 1 2\n"
                     "OutputVariable: y\n  range: 0 1\n  term: c Constant 1\n"
                     "RuleBlock:\n  rule: if x is a then y is c\n  rule: if x is b then y is c\n",
                     FuzzyFormat::fll, "two inputs of one name");
  expect_same_import("Engine: bad\nInputVariable: x\n  rule: if x is a then y is c\n",
                     FuzzyFormat::fll, "a rule outside a rule block");
  expect_same_import("Engine: bad\nRuleBlock: r\n  enabled: maybe\n", FuzzyFormat::fll,
                     "a bad boolean in a rule block");
  expect_same_import("Engine: bad\nRuleBlock: r\n  colour: red\n", FuzzyFormat::fll,
                     "an unknown key in a rule block");
}

// Each key of a rule block, alone and in sequence (the last of a key given twice counts),
// with values fuzzylite takes and values it refuses: the same block or the same message.
TEST(FuzzyImport, EqualsFuzzylitesOnEveryKeyOfAnFllRuleBlock) {
  const std::string head = "Engine: e\nInputVariable: x\n  range: -1 1\n  term: a Triangle -1 0 1\n"
                           "OutputVariable: y\n  range: -1 1\n  term: c Constant 1\n";
  const std::vector<std::string> blocks = {
      "RuleBlock: r\n",
      "RuleBlock:\n",
      "RuleBlock:   my  block \n",
      "RuleBlock: a:b\n",
      "RuleBlock: r\n  description: some text: with a colon\n",
      "RuleBlock: r\n  description: one\n  description:\n",
      "RuleBlock: r\n  enabled: false\n",
      "RuleBlock: r\n  enabled: false\n  enabled: true\n",
      "RuleBlock: r\n  enabled: True\n",
      "RuleBlock: r\n  enabled:\n",
      "RuleBlock: r\n  enabled: 1\n",
      "RuleBlock: r\n  conjunction: AlgebraicProduct\n",
      "RuleBlock: r\n  conjunction: none\n",
      "RuleBlock: r\n  conjunction: Minimum\n  conjunction:\n",
      "RuleBlock: r\n  conjunction: Maximum\n",
      "RuleBlock: r\n  conjunction: Foo\n",
      "RuleBlock: r\n  disjunction: AlgebraicSum\n",
      "RuleBlock: r\n  disjunction: none\n",
      "RuleBlock: r\n  disjunction: Minimum\n",
      "RuleBlock: r\n  implication: Minimum\n",
      "RuleBlock: r\n  implication: none\n",
      "RuleBlock: r\n  implication: Maximum\n",
      "RuleBlock: r\n  activation: General\n",
      "RuleBlock: r\n  activation: General 2\n",
      "RuleBlock: r\n  activation: Highest 2\n",
      "RuleBlock: r\n  activation: Highest\n",
      "RuleBlock: r\n  activation: Lowest x\n",
      "RuleBlock: r\n  activation: Threshold >= 0.5\n",
      "RuleBlock: r\n  activation: Threshold\n",
      "RuleBlock: r\n  activation: First 2 0.3\n",
      "RuleBlock: r\n  activation: Last 1\n",
      "RuleBlock: r\n  activation: Proportional\n",
      "RuleBlock: r\n  activation: none\n",
      "RuleBlock: r\n  activation: Proportional\n  activation: none\n",
      "RuleBlock: r\n  activation: Maximum\n",
      "RuleBlock: r\n  activation: Foo\n",
      // fuzzylite 5's implication under the key "activation"
      "RuleBlock: r\n  activation: Minimum\n",
      "RuleBlock: r\n  activation: AlgebraicProduct\n",
      "RuleBlock: r\n  activation: Proportional\n  activation: Minimum\n",
      "RuleBlock: r\n  implication: Minimum\n  activation: AlgebraicProduct\n",
      "RuleBlock: r\n  implication: Minimum\n  activation: none\n",
      "RuleBlock: r\n  implication: Minimum\n  activation:\n",
      "RuleBlock: r\n  activation: Minimum 2\n",
      "RuleBlock: r\n  colour: red\n",
      "RuleBlock: r\n  name: s\n",
      "RuleBlock: r\n  Rule: if x is a then y is c\n",
      "RuleBlock: r\n  rules: if x is a then y is c\n",
      "RuleBlock: r\n  term: a Constant 1\n",
      "RuleBlock: r\n  aggregation: Maximum\n",
      "RuleBlock: r\n  rule: if x is a then y is c with 2:3\n",
      "RuleBlock: r\n  rule:\n  rule: if x is a then y is c\n",
      "RuleBlock: r\n  rule: if x is a then y is c\n  colour: red\n",
      "RuleBlock: r\n  rule   :   if x  is a then y is c  \n\tdescription\t:\ta  b\t\n",
      "RuleBlock: r\r\n  enabled: false\r\n  rule: if x is a then y is c\r\n",
      "RuleBlock: r\n  description: d # a comment\n  rule: if x is a then y is c # a comment\n",
      "RuleBlock: r\n  noColonHere\n",
  };
  for (const std::string& b : blocks) expect_same_import(head + b, FuzzyFormat::fll, "block [" + b + "]");
  std::string all;
  for (const std::string& b : blocks)
    if (b.find("Foo") == std::string::npos && b.find("Maximum") == std::string::npos) all += b;
  expect_same_import(head + all, FuzzyFormat::fll, "the blocks one after the other");
}

// FIS with inputs x1 (3 terms), x2 (2 terms) and output y (2 terms) around `rules`.
std::string fis_with_rules(const std::vector<std::string>& rules, bool rules_first = false) {
  const std::string system =
      "[System]\nName='f'\nType='sugeno'\nAndMethod='min'\nOrMethod='max'\nDefuzzMethod='wtaver'\n";
  const std::string inputs =
      "[Input1]\nName='x1'\nRange=[0 1]\nNumMFs=3\nMF1='a':'trimf',[0 0.25 0.5]\n"
      "MF2='b':'trimf',[0.25 0.5 0.75]\nMF3='a':'trimf',[0.5 0.75 1]\n"
      "[Input2]\nName='x2'\nRange=[0 1]\nNumMFs=2\nMF1='p':'gaussmf',[0.2 0]\nMF2='q':'gaussmf',[0.2 1]\n";
  const std::string output =
      "[Output1]\nName='y'\nRange=[0 1]\nNumMFs=2\nMF1='u':'constant',[0]\nMF2='v':'linear',[1 2 3]\n";
  std::string r = "[Rules]\n";
  for (const std::string& line : rules) r += line + "\n";
  return rules_first ? system + r + inputs + output : system + inputs + output + r;
}

TEST(FuzzyImport, EqualsFuzzylitesOnEveryKindOfFisRule) {
  const std::vector<std::string> rules = {
      "1 1, 1 (1) : 1",     "3 2, 2 (0.5) : 1",  "2 0, 1 (1) : 2",   "-1 2, 2 (1) : 1",
      "1.2 2.05, 1 (1) : 1", "1.3 1.4, 2 (1) : 2", "1.01 2.99, 1 (1) : 1", "0.99 1, 1 (1) : 1",
      "1 1, -2 (1) : 1",    "0 0, 1 (1) : 1",     "1 1, 0 (1) : 1",
  };
  for (const std::string& r : rules) expect_same_import(fis_with_rules({r}), FuzzyFormat::fis, "rule [" + r + "]");
  expect_same_import(fis_with_rules(rules), FuzzyFormat::fis, "all rules");
  expect_same_import(fis_with_rules(rules, true), FuzzyFormat::fis, "rules before the variables");
  for (const char* bad : {"4 1, 1 (1) : 1", "1 1, 1 (1) : 3", "1 1 1, 1 (1) : 1",
                                 "1 1 1 (1) : 1", "1 1, 1 (1) 1", "1.7 1, 1 (1) : 1",
                                 "1 1, 1 (1), : 1", "1 1, 1 (x) : 1"})
    expect_same_import(fis_with_rules({"1 1, 1 (1) : 1", bad}), FuzzyFormat::fis, std::string("bad rule [") + bad + "]");
  expect_same_import(fis_with_rules({"1 1, 1 (1) : 1"}) + "[Rules]\n2 2, 2 (1) : 1\n",
                     FuzzyFormat::fis, "two rule sections");
}

// FIS of `inputs` inputs and `outputs` outputs of 3, 2, 1 ... terms (x1: a b a, x2: p q, x3:
// g; y: u v, z: w, t: k), `rules` its [Rules] section, header line included.
std::string fis_of(std::size_t inputs, std::size_t outputs, const std::string& rules) {
  const char* in[] = {"[Input1]\nName='x1'\nRange=[0 1]\nNumMFs=3\nMF1='a':'trimf',[0 0.25 0.5]\n"
                      "MF2='b':'trimf',[0.25 0.5 0.75]\nMF3='a':'trimf',[0.5 0.75 1]\n",
                      "[Input2]\nName='x2'\nRange=[0 1]\nNumMFs=2\nMF1='p':'gaussmf',[0.2 0]\n"
                      "MF2='q':'gaussmf',[0.2 1]\n",
                      "[Input3]\nName='x3'\nRange=[0 1]\nNumMFs=1\nMF1='g':'trimf',[0 0.5 1]\n"};
  const char* out[] = {"[Output1]\nName='y'\nRange=[0 1]\nNumMFs=2\nMF1='u':'constant',[0]\n"
                       "MF2='v':'linear',[1 2 3]\n",
                       "[Output2]\nName='z'\nRange=[0 1]\nNumMFs=1\nMF1='w':'constant',[1]\n",
                       "[Output3]\nName='t'\nRange=[0 1]\nNumMFs=1\nMF1='k':'constant',[2]\n"};
  std::string s = "[System]\nName='f'\nType='sugeno'\nAndMethod='prod'\nOrMethod='probor'\n"
                  "DefuzzMethod='wtsum'\n";
  for (std::size_t i = 0; i < inputs; ++i) s += in[i];
  for (std::size_t i = 0; i < outputs; ++i) s += out[i];
  return s + rules;
}

// One rule line in every shape fuzzylite reads or refuses, against 1 to 3 inputs and outputs:
// the connector (1, 2, another, needed or not), the weight in odd parentheses, the codes
// (hedges, 0 within fuzzylite's tolerance, not numbers), the counts, the order of the errors.
TEST(FuzzyImport, EqualsFuzzylitesOnEveryShapeOfAFisRuleLine) {
  struct Case {
    std::size_t inputs, outputs;
    const char* line;
  };
  const std::vector<Case> cases = {
      // connectors
      {2, 1, "1 1, 1 (1) : 2"}, {2, 1, "1 1, 1 (1) : 3"}, {2, 1, "1 1, 1 (1) : 0"},
      {2, 1, "1 1, 1 (1) : x"}, {2, 1, "1 1, 1 (1) : 1 2"}, {2, 1, "1 1, 1 (1) : 01"},
      {2, 1, "1 1, 1 (1) : 1.0"}, {2, 1, "1 1, 1 (1) : +1"}, {2, 1, "1 1, 1 (1) :\t1"},
      {2, 1, "1 1, 1 (1) :: 1"}, {2, 1, "1 1, 1 (1) : 1 % comment"}, {2, 1, "1 1,1 (1):1"},
      {1, 1, "1, 1 (1) : 3"}, {1, 1, "1, 1 (1) : x[x]"}, {2, 1, "0 1, 1 (1) : 3"},
      {2, 1, "1 0, 1 (1) : 3"}, {2, 1, "0 0, 1 (1) : 3"}, {3, 1, "1 1 1, 1 (1) : 2"},
      {3, 1, "1 0 -1, 1 (1) : 2"}, {3, 1, "0 0 1, 1 (1) : 7"},
      // weights
      {2, 1, "1 1, 1 (0.5) : 1"}, {2, 1, "1 1, 1 0.5 : 1"}, {2, 1, "1 1, 1 ((0.5)) : 1"},
      {2, 1, "1 1, 1 (0.5 : 1"}, {2, 1, "1 1, 1 0.5) : 1"}, {2, 1, "1 1, 1 (1)2 : 1"},
      {2, 1, "1 1, 1 1(2) : 1"}, {2, 1, "1 1, 1 (2)x : 1"}, {2, 1, "1 1, 1 () : 1"},
      {2, 1, "1 1, 1 ( 0.5 ) : 1"}, {2, 1, "1 1, 1 (0.5) (2) : 1"}, {2, 1, "1 1, 1(1) : 1"},
      {2, 1, "1 1, 1 (x) : 1"}, {2, 1, "1 1, 1 (nan) : 1"}, {2, 1, "1 1, 1 (inf) : 1"},
      {2, 1, "1 1, 1 (0) : 1"}, {2, 1, "1 1, 1 (-1) : 1"}, {2, 1, "1 1, 1 (1e0) : 1"},
      {2, 1, "1 1, 1 (1.0000001) : 1"}, {2, 1, "1 1, 1 (1.00001) : 1"},
      {2, 1, "1 1, 1 (0.12345) : 1"},
      // codes
      {2, 2, "1 -1, -1 -1 (1) : 2"}, {2, 2, "1 1, 1 0 (1) : 1"}, {2, 2, "1 1, 0 1 (1) : 1"},
      {2, 2, "1 1, 0 0 (1) : 1"}, {2, 2, "-0.0 0, 0 0 (1) : 1"}, {2, 1, "1e0 1, 1 (1) : 1"},
      {2, 1, "1e-9 1, 1 (1) : 1"}, {2, 1, "-1e-9 1, 1 (1) : 1"}, {2, 1, "1e-5 1, 1 (1) : 1"},
      {2, 1, "1 1, -1e-9 (1) : 1"}, {2, 1, "1 1, -1e-5 (1) : 1"}, {2, 1, "0.2 1, 1 (1) : 1"},
      {2, 1, "-0.2 1, 1 (1) : 1"}, {2, 1, "0.5 1, 1 (1) : 1"}, {2, 1, "1.99 1, 1 (1) : 1"},
      {2, 1, "3.9 1, 1 (1) : 1"}, {2, 1, "-3.9 1, 1 (1) : 1"}, {2, 1, "1.1 2.1, 1.3 (1) : 1"},
      {2, 1, "x 1, 1 (1) : 1"}, {2, 1, "1 1, x (1) : 1"}, {2, 1, "nan 1, 1 (1) : 1"},
      {2, 1, "inf 1, 1 (1) : 1"}, {2, 1, "1 2, 2 (1) : 1"}, {2, 1, "1 3, 1 (1) : 1"},
      {2, 1, "1 1, 3 (1) : 1"}, {2, 2, "1 1, 1 2 (1) : 1"}, {1, 1, "1\t1, 1 (1) : 1"},
      {3, 3, "1 1 1, 1 1 1 (1) : 1"}, {3, 3, "0 2 1, 2 -1 0 (0.25) : 2"},
      // counts and shapes
      {2, 1, "1 1 1, 1 (1) : 1"}, {2, 1, "1, 1 (1) : 1"}, {2, 1, "1 1, 1 : 1"},
      {2, 1, "1 1, 1 1 1 (1) : 1"}, {2, 1, "1 1, (1) : 1"}, {2, 1, "1 1,  : 1"},
      {2, 1, "1 1 1, : 1"}, {2, 1, "1 1, 1 1 1 1 1"}, {2, 1, "1 1 1 (1) : 1"},
      {2, 1, "1 1, 1, 1 (1) : 1"}, {2, 1, "1 1,, 1 (1) : 1"}, {2, 1, ", 1 (1) : 1"},
      {2, 1, "1 1 : 1, 1 (1)"}, {2, 1, "1 1, 1 (1) : 1 : 2"}, {2, 1, "1 1, 1 (1) :"},
      {2, 1, "1\t1,\t1\t(1)\t:\t1"}, {2, 1, "1  1 ,  1   (1)  :  1"}, {2, 1, "[rules]"},
      {2, 1, "]"}, {0, 0, ", (1) : 1"}, {0, 1, ", 1 (1) : 1"}, {1, 0, "1, (1) : 1"},
      // the first error fuzzylite finds
      {2, 1, "x 1 1, 1 (1) : 1"}, {2, 1, "1 1 1, 1 1 (1) : 1"}, {2, 1, "x 1, 1 1 (1) : 1"},
      {2, 1, "1 1, x 1 (1) : 1"}, {2, 1, "1 1, 1 1 (x) : 1"}, {2, 1, "4 1, 1 (x) : 1"},
      {2, 1, "4 1, 1 (1) : 3"}, {2, 1, "1 1, 1 (x) : 3"}, {2, 1, "x 1, 1 (1) : 3"},
      {2, 1, "1 1 1, 1 (1) : 3"}, {2, 1, "4 1, x (1) : 1"}, {2, 1, "x 1, 1 (y) : 1"},
      {2, 1, "4 x, 1 (1) : 1"}, {2, 1, "1 1, 3 (x) : 1"}, {2, 1, "1 1, x (y) : 1"},
      {2, 2, "1 1, 3 1 (1) : 3"}, {2, 1, "1 4, 1 (1) : 3"}, {2, 1, "1 x, 1 (1) : 3"},
  };
  for (const Case& c : cases)
    expect_same_import(fis_of(c.inputs, c.outputs, std::string("[Rules]\n") + c.line + "\n"),
                       FuzzyFormat::fis,
                       fmt::format("{} inputs, {} outputs, rule [{}]", c.inputs, c.outputs, c.line));
}

// A [Rules] section's header line is not a rule, whatever follows "[Rules]"; every line after
// it is one, even one in brackets; a section may be empty or come twice.
TEST(FuzzyImport, EqualsFuzzylitesOnEveryShapeOfAFisRulesSection) {
  for (const char* rules : {"[Rules]\n", "[Rules] extra\n1 1, 1 (1) : 1\n", "[Rules]\n[Rules]\n",
                            "[Rules]\n1 1, 1 (1) : 1\n[rules]\n", "[Rules]\n[Foo]\n1 1, 1 (1) : 1\n",
                            "[Rules]\n1 1, 1 (1) : 1\n\n  \n2 2, 1 (0.5) : 2\n",
                            "[Rules]\n1 1, 1 (1) : 1 # a comment\n",
                            "[Rules]\r\n1 1, 1 (1) : 1\r\n2 2, 1 (1) : 1\r\n"})
    expect_same_import(fis_of(2, 1, rules), FuzzyFormat::fis, std::string("section [") + rules + "]");
}

// The loader polls the stop flag: a set flag stops an import and a copy.
TEST(FuzzyImport, ASetStopFlagStopsTheImportAndTheCopy) {
  const std::string text = fll_with_rules({"if x is a then y is c"});
  const std::atomic<bool> stop{true};
  EXPECT_THROW((void)fuzzy_io::import_engine(text, FuzzyFormat::fll, &stop), fuzzy_io::FuzzyLoadStopped);
  const std::unique_ptr<fl::Engine> e = fuzzy_io::import_engine(text, FuzzyFormat::fll);
  EXPECT_THROW((void)fuzzy_io::clone_engine(*e, &stop), fuzzy_io::FuzzyLoadStopped);
  EXPECT_THROW((void)fuzzy_io::fuzzy_system_from_text(text, FuzzyFormat::fll, "t.fll", &stop),
               fuzzy_io::FuzzyLoadStopped);
}

}  // namespace
