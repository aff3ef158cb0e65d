/// @file
/// Checked reading of JSON values for the descriptor parser: every problem becomes an Issue at
/// the value's JSON pointer, and reading goes on so that one parse reports all of them.
/// Internal to src/sgfpt/io. The Object reader is used by the descriptor parser
/// (descriptor.cpp, descriptor_fuzzy.*); its helpers by the other parsers and writers:
/// pointer_token / type_name / number_text (suite.cpp, suite_parse.cpp, accuracy_parse.cpp,
/// accuracy_write.cpp) and parse_strict (input_file.cpp; also tests/test_input_file.cpp,
/// benchmarks/bench_parse.cpp and fuzz/fuzz_entry.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/enum_names.hpp>
#include <sgfpt/params.hpp>

namespace sgfpt::io::detail {

using nlohmann::json;

// RFC 6901 escaping of one reference token ('~' -> "~0", '/' -> "~1").
std::string pointer_token(std::string_view key);
// "a string", "a boolean", "null", ... for "expected X, got Y" messages.
std::string type_name(const json& value);
// Shortest text that parses back to the same double ("0", "-1", "1e-12").
std::string number_text(double x);
// The integers within `range` and [lo, hi] (the type's), both bounds: "in [1, 2147483647]".
std::string integer_range(const Range& range, long long lo, long long hi);

class Issues {
 public:
  void add(std::string pointer, std::string message) {
    list_.push_back({std::move(pointer), std::move(message)});
  }
  bool empty() const { return list_.empty(); }
  std::size_t size() const { return list_.size(); }
  std::vector<Issue> take() { return std::move(list_); }

 private:
  std::vector<Issue> list_;
};

// The admissible values of a number (sgfpt/params.hpp).
using sgfpt::any_finite;
using sgfpt::at_least;
using sgfpt::non_negative;
using sgfpt::positive;
using sgfpt::Range;

// One JSON object of the descriptor. An absent object (nullptr) reads as an empty one, so every
// field takes its default; a present non-object adds "expected an object" and reads as empty.
// The reading functions take the default in `out`, overwrite it with a valid given value and
// return false (after adding an issue) when the value is present but invalid, or required but
// missing.
class Object {
 public:
  Object(const json* value, std::string pointer, Issues& issues);

  const std::string& pointer() const { return pointer_; }
  std::string at(std::string_view key) const { return pointer_ + "/" + pointer_token(key); }
  bool is_object() const { return object_ != nullptr; }
  const json* get(std::string_view key) const;
  bool has(std::string_view key) const { return get(key) != nullptr; }
  Issues& issues() const { return *issues_; }
  Object object(std::string_view key) const { return Object(get(key), at(key), *issues_); }

  // Keys outside `allowed` are errors: those in `foreign` (valid for another kind) as
  // "'key' does not apply to <foreign_owner>", the rest as "unknown key", with a did-you-mean
  // among `allowed`.
  void check_keys(std::span<const std::string_view> allowed,
                  std::span<const std::string_view> foreign = {},
                  std::string_view foreign_owner = {}) const;

  bool number(std::string_view key, double& out, const Range& range = any_finite) const;
  bool required_number(std::string_view key, double& out, const Range& range = any_finite) const;
  // A JSON integer, or a float with an integral value, within `range` and the range of `out`'s
  // type (int or long).
  bool integer(std::string_view key, int& out, const Range& range = any_finite) const;
  bool integer(std::string_view key, long& out, const Range& range = any_finite) const;
  bool string(std::string_view key, std::string& out) const;
  bool required_string(std::string_view key, std::string& out) const;  // non-empty
  // An array of exactly 2 numbers, each within `range`.
  bool pair(std::string_view key, std::array<double, 2>& out,
            const Range& range = any_finite) const;
  // An array of exactly n numbers, each within `range`.
  bool numbers(std::string_view key, std::vector<double>& out, std::size_t n,
               const Range& range = any_finite) const;
  // One of `names`; `out` is the index. With required, a missing key is an error.
  bool choice(std::string_view key, std::span<const std::string_view> names,
              std::string_view what, std::size_t& out, bool required) const;

  template <class E>
  bool enumeration(std::string_view key, E& out, bool required = false) const {
    std::size_t index = static_cast<std::size_t>(out);
    if (!choice(key, EnumNames<E>::names, EnumNames<E>::what, index, required)) return false;
    out = static_cast<E>(index);
    return true;
  }

  void missing(std::string_view key, std::string_view expected) const;

 private:
  const json* object_ = nullptr;  // null when absent or not an object
  std::string pointer_;
  Issues* issues_;
};

// Checks one number (finite, within range); adds an issue at `pointer` and returns false if not.
bool check_number(const json& value, const std::string& pointer, const Range& range,
                  Issues& issues, double& out);

// Objects and arrays nest at most this deep (the root container is level 1).
inline constexpr std::size_t kMaxJsonDepth = 64;

// nlohmann::json::parse, plus a DescriptorError listing every duplicate key (which the plain
// parser would silently resolve to the last value), or naming the pointer where a 65th level of
// nesting starts (thrown as soon as the parser reaches it). Linear in the size of `text`.
// Syntax errors throw json::parse_error.
json parse_strict(const std::string& text);

// "a, b, c" for messages.
std::string join(std::span<const std::string_view> names);

/// The fixed keys the reader accepts in each object of a descriptor, by normalised pointer (`qj`
/// for q1 … qn, `i` for an index, `{sin,cos}` for either slot), besides the kinds' parameters:
/// docs/descriptor.md must describe each (descriptor_doc.cpp).
std::vector<std::pair<std::string, std::vector<std::string>>> descriptor_key_lists();

}  // namespace sgfpt::io::detail
