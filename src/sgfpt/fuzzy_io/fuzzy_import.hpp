/// @file
/// fuzzylite's importers and Engine copy in time linear in the file (docs/model.md §5.1).
/// fuzzylite 6 loads every rule by looking its variables and terms up by name in the engine's
/// lists, one scan per token, so that a file of n rules over n terms takes O(n²) (10⁵ rules:
/// minutes); Engine::clone reloads every rule the same way. Here fuzzylite's importers run with
/// the two methods that read rules (an FLL rule block, a FIS [Rules] section) replaced by
/// sgfpt's own, which load each rule by RuleLoader: fuzzylite's Rule::load against a stand-in
/// engine that holds only the variables and terms the rule's tokens name (the first of each
/// name, which is what fuzzylite's lookups find); the propositions then point at the engine's
/// own variables. The common rule "if x is a then y is b [with w]" of plain names is built
/// directly, as Rule::load would build it. The engine, its loaded and unloaded rules and every
/// message are those of fuzzylite's importers (tests/test_fuzzy_import.cpp compares them on
/// every example file and on crafted rule blocks and rule lines).
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <sgfpt/fuzzy_io/fuzzy_file.hpp>

namespace fl {
class Engine;
class Rule;
}  // namespace fl

namespace sgfpt::fuzzy_io {

/// fl::FllImporter().fromString(text) or fl::FisImporter().fromString(text): the same engine,
/// the same exceptions. With `stop`, polls *stop per line of a rule block and per term, and
/// throws FuzzyLoadStopped once it is true.
std::unique_ptr<fl::Engine> import_engine(const std::string& text, FuzzyFormat format,
                                          const std::atomic<bool>* stop = nullptr);

/// fl::Engine::clone(): the same copy, its rules loaded in linear time; polls `stop` per rule.
std::unique_ptr<fl::Engine> clone_engine(const fl::Engine& engine,
                                         const std::atomic<bool>* stop = nullptr);

/// Loads rules against one engine as rule.load(&engine) does (the same result, the same
/// exceptions), each in time linear in the rule's text. The engine must not change meanwhile,
/// except by adding variables, which sync() then takes in.
class RuleLoader {
 public:
  /// Indexes `engine`'s variables and terms (the first of each name, as fuzzylite finds them).
  explicit RuleLoader(const fl::Engine& engine);
  ~RuleLoader();  ///< Releases the stand-in engine (it owns none of the engine's objects).
  /// @{
  /// One loader per engine.
  RuleLoader(const RuleLoader&) = delete;
  RuleLoader& operator=(const RuleLoader&) = delete;
  /// @}

  /// Takes in the variables added to the engine since the last call (or construction).
  void sync();
  /// rule.load(&engine).
  void load(fl::Rule& rule);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace sgfpt::fuzzy_io
