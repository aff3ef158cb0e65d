#include <sgfpt/io/descriptor_reader.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <unordered_set>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/spelling.hpp>

namespace sgfpt::io {

std::string did_you_mean(const std::string& key, const std::vector<std::string>& known) {
  return closest_name(key, known);  // the core's, which the integrators' schemas use too
}

}  // namespace sgfpt::io

namespace sgfpt::io::detail {

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string type_name(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string number_text(double x) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

std::string join(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  return out;
}

namespace {

std::string expected_number(const Range& range) {
  const std::string bound = range.text();
  return bound.empty() ? "expected a finite number" : "expected a number " + bound;
}

}  // namespace

bool check_number(const json& value, const std::string& pointer, const Range& range,
                  Issues& issues, double& out) {
  if (!value.is_number()) {
    issues.add(pointer, "expected a number, got " + type_name(value) +
                            (value.is_string() ? " \"" + value.get<std::string>() + "\"" : ""));
    return false;
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) {
    issues.add(pointer, expected_number(range) + ", got a non-finite value");
    return false;
  }
  if (!range.contains(x)) {
    issues.add(pointer, expected_number(range) + ", got " + number_text(x));
    return false;
  }
  out = x;
  return true;
}

Object::Object(const json* value, std::string pointer, Issues& issues)
    : pointer_(std::move(pointer)), issues_(&issues) {
  if (value == nullptr) return;
  if (value->is_object()) {
    object_ = value;
  } else {
    issues_->add(pointer_, "expected an object, got " + type_name(*value));
  }
}

const json* Object::get(std::string_view key) const {
  if (object_ == nullptr) return nullptr;
  const auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

void Object::missing(std::string_view key, std::string_view expected) const {
  issues_->add(at(key), "required key '" + std::string(key) + "' is missing (expected " +
                            std::string(expected) + ")");
}

void Object::check_keys(std::span<const std::string_view> allowed,
                        std::span<const std::string_view> foreign,
                        std::string_view foreign_owner) const {
  if (object_ == nullptr) return;
  const auto contains = [](std::span<const std::string_view> set, const std::string& key) {
    return std::find(set.begin(), set.end(), key) != set.end();
  };
  for (const auto& item : object_->items()) {
    const std::string& key = item.key();
    if (contains(allowed, key)) continue;
    if (contains(foreign, key)) {
      issues_->add(at(key), "'" + key + "' does not apply to " + std::string(foreign_owner));
      continue;
    }
    const std::string suggestion =
        did_you_mean(key, std::vector<std::string>(allowed.begin(), allowed.end()));
    std::string message = "unknown key '" + key + "'";
    if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
    else message += "; expected one of " + join(allowed);
    issues_->add(at(key), std::move(message));
  }
}

bool Object::number(std::string_view key, double& out, const Range& range) const {
  const json* value = get(key);
  return value == nullptr || check_number(*value, at(key), range, *issues_, out);
}

bool Object::required_number(std::string_view key, double& out, const Range& range) const {
  if (!has(key)) {
    missing(key, expected_number(range).substr(9));  // drop "expected "
    return false;
  }
  return number(key, out, range);
}

std::string integer_range(const Range& range, long long lo, long long hi) {
  // The range's ends as integers, where they are tighter than the type's.
  if (range.lo > static_cast<double>(lo)) {
    const double c = range.lo_open ? std::floor(range.lo) + 1 : std::ceil(range.lo);
    if (c < 0x1p63) lo = std::max(lo, static_cast<long long>(c));
  }
  if (range.hi < static_cast<double>(hi)) {
    const double f = range.hi_open ? std::ceil(range.hi) - 1 : std::floor(range.hi);
    if (f >= -0x1p63) hi = std::min(hi, static_cast<long long>(f));
  }
  return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

namespace {

// A JSON integer, or a float with an integral value, within `range` and [lo, hi]. JSON integers
// are taken exactly (not through a double, which would round those above 2^53). Messages name
// both ends of what is accepted (the type's too: /output/every is an int).
bool read_integer(const json& value, const std::string& pointer, const Range& range,
                  long long lo, long long hi, Issues& issues, long long& out) {
  double x = 0.0;
  Issues local;
  if (!check_number(value, pointer, any_finite, local, x) || std::floor(x) != x) {
    issues.add(pointer, "expected an integer " + integer_range(range, lo, hi) + ", got " +
                            (value.is_number() ? value.dump() : type_name(value)));
    return false;
  }
  bool representable = false;  // within [lo, hi], so that `out` holds it exactly
  long long n = 0;
  if (value.is_number_unsigned()) {
    const auto u = value.get<unsigned long long>();
    representable = u <= static_cast<unsigned long long>(hi);
    n = representable ? static_cast<long long>(u) : 0;
  } else if (value.is_number_integer()) {
    n = value.get<long long>();
    representable = n >= lo && n <= hi;
  } else {  // an integral double: [-2^63, 2^63) converts exactly, then the bounds
    representable = x >= -0x1p63 && x < 0x1p63;
    n = representable ? static_cast<long long>(x) : 0;
    representable = representable && n >= lo && n <= hi;
  }
  if (!representable || !range.contains(x)) {
    issues.add(pointer, "expected an integer " + integer_range(range, lo, hi) + ", got " + value.dump());
    return false;
  }
  out = n;
  return true;
}

}  // namespace

bool Object::integer(std::string_view key, int& out, const Range& range) const {
  const json* value = get(key);
  if (value == nullptr) return true;
  long long n = 0;
  if (!read_integer(*value, at(key), range, INT_MIN, INT_MAX, *issues_, n)) return false;
  out = static_cast<int>(n);
  return true;
}

bool Object::integer(std::string_view key, long& out, const Range& range) const {
  const json* value = get(key);
  if (value == nullptr) return true;
  long long n = 0;
  if (!read_integer(*value, at(key), range, LONG_MIN, LONG_MAX, *issues_, n)) return false;
  out = static_cast<long>(n);
  return true;
}

bool Object::string(std::string_view key, std::string& out) const {
  const json* value = get(key);
  if (value == nullptr) return true;
  if (!value->is_string()) {
    issues_->add(at(key), "expected a string, got " + type_name(*value));
    return false;
  }
  out = value->get<std::string>();
  return true;
}

bool Object::required_string(std::string_view key, std::string& out) const {
  if (!has(key)) {
    missing(key, "a non-empty string");
    return false;
  }
  std::string s;
  if (!string(key, s)) return false;
  if (s.empty()) {
    issues_->add(at(key), "expected a non-empty string");
    return false;
  }
  out = std::move(s);
  return true;
}

bool Object::pair(std::string_view key, std::array<double, 2>& out, const Range& range) const {
  std::vector<double> v(out.begin(), out.end());
  if (!numbers(key, v, 2, range)) return false;
  out = {v[0], v[1]};
  return true;
}

bool Object::numbers(std::string_view key, std::vector<double>& out, std::size_t n,
                     const Range& range) const {
  const json* value = get(key);
  if (value == nullptr) return true;
  if (!value->is_array() || value->size() != n) {
    issues_->add(at(key), "expected an array of " + std::to_string(n) + " number" +
                              (n == 1 ? "" : "s") + ", got " +
                              (value->is_array() ? "an array of " + std::to_string(value->size())
                                                 : type_name(*value)));
    return false;
  }
  std::vector<double> result(n);
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    ok = check_number((*value)[i], at(key) + "/" + std::to_string(i), range, *issues_,
                      result[i]) && ok;
  }
  if (ok) out = std::move(result);
  return ok;
}

bool Object::choice(std::string_view key, std::span<const std::string_view> names,
                    std::string_view what, std::size_t& out, bool required) const {
  const json* value = get(key);
  if (value == nullptr) {
    if (required) missing(key, "one of " + join(names));
    return !required;
  }
  if (!value->is_string()) {
    issues_->add(at(key), "expected a string (one of " + join(names) + "), got " +
                              type_name(*value));
    return false;
  }
  const std::string name = value->get<std::string>();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) {
    out = static_cast<std::size_t>(it - names.begin());
    return true;
  }
  std::string message =
      "unknown " + std::string(what) + " '" + name + "'; expected one of " + join(names);
  const std::string suggestion =
      did_you_mean(name, std::vector<std::string>(names.begin(), names.end()));
  if (!suggestion.empty()) message += "; did you mean '" + suggestion + "'?";
  issues_->add(at(key), std::move(message));
  return false;
}

namespace {

// The SAX events of nlohmann's DOM parser, watched on the way: one frame per open container,
// holding only its own position (the pointer of a value is built from the frames when an issue
// names it), so the work stays linear in the input. (json::parse with a callback is not: it
// scans the parent's members at the end of every object.)
class StrictSax {
 public:
  explicit StrictSax(json& result) : dom_(result) { stack_.reserve(kMaxJsonDepth); }

  bool null() { return value(), dom_.null(); }
  bool boolean(bool b) { return value(), dom_.boolean(b); }
  bool number_integer(json::number_integer_t n) { return value(), dom_.number_integer(n); }
  bool number_unsigned(json::number_unsigned_t n) { return value(), dom_.number_unsigned(n); }
  bool number_float(json::number_float_t x, const json::string_t& s) {
    return value(), dom_.number_float(x, s);
  }
  bool string(json::string_t& s) { return value(), dom_.string(s); }
  bool binary(json::binary_t& b) { return value(), dom_.binary(b); }
  bool start_object(std::size_t n) { return open(true), dom_.start_object(n); }
  bool start_array(std::size_t n) { return open(false), dom_.start_array(n); }
  bool end_object() { return stack_.pop_back(), dom_.end_object(); }
  bool end_array() { return stack_.pop_back(), dom_.end_array(); }
  bool key(json::string_t& k) {
    Frame& frame = stack_.back();
    frame.key = k;
    if (!frame.keys.insert(k).second) duplicates_.add(pointer(), "duplicate key '" + k + "'");
    return dom_.key(k);
  }
  template <class Exception>  // the exact type (parse_error, out_of_range): it is thrown
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    return dom_.parse_error(position, token, e);  // throws it, as json::parse does
  }
  Issues& duplicates() { return duplicates_; }

 private:
  struct Frame {
    bool is_object = false;
    std::string key;  // current member (objects)
    long index = -1;  // current element (arrays)
    std::unordered_set<std::string> keys;
  };
  void value() {
    if (!stack_.empty() && !stack_.back().is_object) ++stack_.back().index;
  }
  void open(bool is_object) {
    value();
    if (stack_.size() == kMaxJsonDepth) {  // before the parser builds anything deeper
      throw DescriptorError(
          {{pointer(), "objects and arrays nested deeper than 64 levels; expected at most 64"}});
    }
    stack_.push_back({is_object, {}, -1, {}});
  }
  // The pointer of the current member or element of each open container.
  std::string pointer() const {
    std::string out;
    for (const Frame& f : stack_) {  // appended piecewise: GCC 12 warns falsely on "/" + string
      out += '/';
      out += f.is_object ? pointer_token(f.key) : std::to_string(f.index);
    }
    return out;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> stack_;
  Issues duplicates_;
};

}  // namespace

json parse_strict(const std::string& text) {
  json j;
  StrictSax sax(j);
  json::sax_parse(text, &sax);
  if (!sax.duplicates().empty()) throw DescriptorError(sax.duplicates().take());
  return j;
}

}  // namespace sgfpt::io::detail
