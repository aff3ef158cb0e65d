// The tune descriptor's reference (docs/descriptor.md, "The tune descriptor") says what the
// reader enforces, read from the reference's own text: every value a row lists is accepted and
// an unlisted one refused at its pointer; the integer ranges' ends are the reader's; the name
// rule is; a default shown is what the reader takes when the key is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/tune/tune.hpp>
#include <sgfpt/tune/tune_doc.hpp>

#include "suite_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using Pointer = ordered_json::json_pointer;
namespace tune = sgfpt::tune;

// A small tune (as tests/test_tune.cpp's) that sets one key of every object, a constraint too.
ordered_json base_tune() {
  ordered_json b = ordered_json::parse(
      suite_test::read_text(fs::path(SGFPT_SOURCE_DIR) / "experiments/paper/fully_soft_nonadaptive.json"));
  b["duration"] = 0.5;
  b["controller"]["model"] = {{"kind", "exact"}};
  b["initial_state"] = {{"q", {0.9, 0.0}}, {"qdot", {0.36, 0.45}}};
  return {{"name", "quad"},
          {"scenarios", {{"name", "sc"}, {"experiments", {b}}}},
          {"parameters", {{"/initial_state/q/0", {{"low", 0.5}, {"high", 1.3}, {"start", 0.7}}}}},
          {"objective", {{"metric", "ise"}, {"joints", "sum"}}},
          {"constraints", {{{"metric", "max_abs_torque_run"}, {"at_most", 1e9}}}},
          {"optimizer", {{"kind", "bobyqa"}, {"evaluations", 10}}}};
}

// The reference's pointer as one of base_tune's.
std::string concrete(std::string p) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"<pointer>", "~1initial_state~1q~10"}, {"<k>", "0"}})
    if (const auto at = p.find(from); at != std::string::npos) p.replace(at, from.size(), to);
  return p;
}

// The pointers of the reader's issues; empty when it accepts the descriptor.
std::vector<std::string> issues_of(const ordered_json& t) {
  try {
    (void)tune::tune_from_json(t, SGFPT_SOURCE_DIR);
    return {};
  } catch (const sgfpt::io::DescriptorError& e) {
    std::vector<std::string> out;
    for (const auto& i : e.issues()) out.push_back(i.pointer + ": " + i.message);
    return out;
  }
}

bool refused_at(const ordered_json& t, const std::string& pointer) {
  const std::vector<std::string> issues = issues_of(t);
  return std::any_of(issues.begin(), issues.end(), [&](const std::string& i) { return i.starts_with(pointer + ": "); });
}

ordered_json with(const std::string& pointer, const ordered_json& value) {
  ordered_json t = base_tune();
  t[Pointer(pointer)] = value;
  return t;
}

// Everything the reader made of a descriptor but the scenarios, to compare two readings.
std::string digest(const tune::TuneSpec& s) {
  std::string out = s.name + "|" + s.description + "|";
  for (const auto& p : s.parameters)
    out += fmt::format("{} {} {} {} {}|", p.pointer, p.low, p.high, static_cast<int>(p.scale), p.start);
  out += fmt::format("{} {} {}|", s.objective.metric, static_cast<int>(s.objective.joints),
                     static_cast<int>(s.objective.scenarios));
  for (const auto& c : s.constraints)
    out += fmt::format("{} {} {} {}|", c.metric, static_cast<int>(c.joints), static_cast<int>(c.scenarios), c.at_most);
  return out + fmt::format("{} {} {}", static_cast<int>(s.method), s.evaluations, s.seed);
}

// The tune table's rows: pointer, type, default, allowed, meaning (no cell holds a '|').
struct Row {
  std::string pointer, type, default_value, allowed;
};
std::vector<Row> tune_rows() {
  const std::string doc = tune::tune_reference();
  std::vector<Row> rows;
  const std::regex row(R"(\| `([^`]+)` \| ([^|]*) \| ([^|]*) \| ([^|]*) \| [^|]* \|)");
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it)
    rows.push_back({(*it)[1], (*it)[2], (*it)[3], (*it)[4]});
  return rows;
}

// The names a cell lists after "one of", up to a ';'.
std::vector<std::string> listed(const std::string& cell) {
  const auto from = cell.find("one of ");
  if (from == std::string::npos) return {};
  const std::string list = cell.substr(from, cell.find(';', from) - from);
  std::vector<std::string> out;
  const std::regex name("`([^`]*)`");
  for (std::sregex_iterator it(list.begin(), list.end(), name), end; it != end; ++it) out.push_back((*it)[1]);
  return out;
}

// A decimal's successor (2^64 - 1 + 1 does not fit an integer type).
std::string plus_one(std::string s) {
  int i = static_cast<int>(s.size()) - 1;
  for (; i >= 0 && s[i] == '9'; --i) s[i] = '0';
  if (i < 0) return "1" + s;
  ++s[i];
  return s;
}

}  // namespace

TEST(TuneDoc, TheBaseTuneIsAccepted) {
  const std::vector<std::string> issues = issues_of(base_tune());
  EXPECT_TRUE(issues.empty()) << issues.front();
  EXPECT_GE(tune_rows().size(), 19u);
}

TEST(TuneDoc, EveryListedValueIsAcceptedAndAnUnlistedOneRefused) {
  int rows = 0, values = 0;
  for (const Row& r : tune_rows()) {
    const std::vector<std::string> names = listed(r.allowed);
    if (names.empty()) continue;
    SCOPED_TRACE(r.pointer);
    ++rows;
    const std::string p = concrete(r.pointer);
    for (const std::string& n : names) {
      const std::vector<std::string> issues = issues_of(with(p, n));
      EXPECT_TRUE(issues.empty()) << n << ": " << issues.front();
      ++values;
      // Near misses: the names are exact, case and all.
      std::string upper = n;
      upper[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(upper[0])));
      EXPECT_TRUE(refused_at(with(p, upper), p)) << upper;
      EXPECT_TRUE(refused_at(with(p, n + "_x"), p)) << n;
    }
    EXPECT_TRUE(refused_at(with(p, ""), p));
    EXPECT_TRUE(refused_at(with(p, 1), p));  // a name, not an index
  }
  // scale, the objective's and the constraint's metric, joints, scenarios, the optimizer's kind.
  EXPECT_EQ(rows, 8);
  EXPECT_GE(values, 2 + 2 * (14 + 3 + 3) + 6);
}

// "a JSON integer in [lo, hi]": both ends accepted, one past either refused, and a float with an
// integral value too.
TEST(TuneDoc, IntegerRangesAreTheReaders) {
  const std::regex range(R"(a JSON integer in \[(\d+), (\d+)\])");
  int checked = 0;
  for (const Row& r : tune_rows()) {
    std::smatch m;
    if (!std::regex_search(r.allowed, m, range)) continue;
    SCOPED_TRACE(r.pointer);
    ++checked;
    const std::string p = concrete(r.pointer), lo = m[1], hi = m[2];
    EXPECT_TRUE(issues_of(with(p, ordered_json::parse(lo))).empty()) << lo;
    EXPECT_TRUE(issues_of(with(p, ordered_json::parse(hi))).empty()) << hi;
    EXPECT_TRUE(refused_at(with(p, ordered_json::parse(plus_one(hi))), p)) << plus_one(hi);
    EXPECT_TRUE(refused_at(with(p, std::stoll(lo) - 1), p)) << lo << " - 1";
    EXPECT_TRUE(refused_at(with(p, 2.0), p));
  }
  EXPECT_EQ(checked, 2);  // evaluations, seed
}

// The name rule as the reference words it: "1-N characters of [class], not starting with a dot".
TEST(TuneDoc, TheNameRuleIsTheReaders) {
  const std::vector<Row> rows = tune_rows();
  const auto name = std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.pointer == "/name"; });
  ASSERT_NE(name, rows.end());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(name->allowed, m, std::regex(R"(1-(\d+) characters of \[A-Za-z0-9(.*)\], not starting with a dot)")))
      << name->allowed;
  const std::size_t most = std::stoul(m[1]);
  const std::string others = m[2];  // besides letters and digits
  EXPECT_TRUE(issues_of(with("/name", std::string(most, 'a'))).empty());
  EXPECT_TRUE(issues_of(with("/name", "Az09" + others)).empty()) << others;
  EXPECT_TRUE(issues_of(with("/name", "a")).empty());
  EXPECT_TRUE(refused_at(with("/name", std::string(most + 1, 'a')), "/name"));
  EXPECT_TRUE(refused_at(with("/name", ""), "/name"));
  EXPECT_TRUE(refused_at(with("/name", ".a"), "/name"));
  for (const char* bad : {"a b", "a/b", "a+b", "ä"}) EXPECT_TRUE(refused_at(with("/name", bad), "/name")) << bad;
}

// A default shown as a JSON value is what the reader takes when the key is absent; each choice's
// other values read differently (so the comparison sees the key).
TEST(TuneDoc, ShownDefaultsAreTheReaders) {
  int checked = 0;
  for (const Row& r : tune_rows()) {
    if (r.default_value.size() < 3 || r.default_value.front() != '`') continue;
    SCOPED_TRACE(r.pointer);
    ++checked;
    const std::string p = concrete(r.pointer);
    const ordered_json value = ordered_json::parse(r.default_value.substr(1, r.default_value.size() - 2));
    ordered_json absent = base_tune();
    const Pointer at(p);
    absent[at.parent_pointer()].erase(at.back());
    const std::string without = digest(tune::tune_from_json(absent, SGFPT_SOURCE_DIR));
    EXPECT_EQ(digest(tune::tune_from_json(with(p, value), SGFPT_SOURCE_DIR)), without) << value;
    for (const std::string& n : listed(r.allowed)) {
      if (n != value) {
        EXPECT_NE(digest(tune::tune_from_json(with(p, n), SGFPT_SOURCE_DIR)), without) << n;
      }
    }
  }
  // description, scale, joints and scenarios of the objective and the constraint, seed.
  EXPECT_EQ(checked, 7);
}
