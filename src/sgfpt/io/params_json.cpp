#include <sgfpt/io/params_json.hpp>

#include <utility>

namespace sgfpt::io::detail {
namespace {

class KeyCollector final : public FieldVisitor {
 public:
  std::vector<std::string> keys;
  void number(std::string_view k, double&, const Range&) override { keys.emplace_back(k); }
  void integer(std::string_view k, long&, const Range&) override { keys.emplace_back(k); }
  void choice(std::string_view k, std::size_t&, std::span<const std::string_view>,
              std::string_view) override {
    keys.emplace_back(k);
  }
  void text(std::string_view k, std::string&) override { keys.emplace_back(k); }
  void invalid(std::string_view, std::string) override {}
  void optional_number(std::string_view k, double&, bool&, const Range&) override {
    keys.emplace_back(k);
  }
  void numbers(std::string_view k, std::vector<double>&, const Range&) override {
    keys.emplace_back(k);
  }
};

class Reader final : public FieldVisitor {
 public:
  explicit Reader(const Object& o) : o_(o) {}
  void number(std::string_view k, double& v, const Range& r) override { o_.number(k, v, r); }
  void required_number(std::string_view k, double& v, const Range& r) override {
    o_.required_number(k, v, r);
  }
  void integer(std::string_view k, long& v, const Range& r) override { o_.integer(k, v, r); }
  void choice(std::string_view k, std::size_t& index, std::span<const std::string_view> names,
              std::string_view what) override {
    o_.choice(k, names, what, index, false);
  }
  void text(std::string_view k, std::string& v) override { o_.string(k, v); }
  void invalid(std::string_view k, std::string message) override {
    o_.issues().add(o_.at(k), std::move(message));
  }
  void optional_number(std::string_view k, double& v, bool& given, const Range& r) override {
    given = o_.has(k);
    o_.number(k, v, r);
  }
  void numbers(std::string_view k, std::vector<double>& v, const Range& r) override {
    o_.numbers(k, v, v.size(), r);
  }
  void required_numbers(std::string_view k, std::vector<double>& v, const Range& r) override {
    if (!o_.has(k)) {
      o_.missing(k, "an array of " + std::to_string(v.size()) + " numbers");
      return;
    }
    o_.numbers(k, v, v.size(), r);
  }

 private:
  const Object& o_;
};

class Writer final : public FieldVisitor {
 public:
  explicit Writer(nlohmann::json& out) : out_(out) {}
  void number(std::string_view k, double& v, const Range&) override { out_[std::string(k)] = v; }
  void integer(std::string_view k, long& v, const Range&) override { out_[std::string(k)] = v; }
  void choice(std::string_view k, std::size_t& index, std::span<const std::string_view> names,
              std::string_view) override {
    out_[std::string(k)] = std::string(names[index]);
  }
  void text(std::string_view k, std::string& v) override { out_[std::string(k)] = v; }
  void invalid(std::string_view, std::string) override {}
  void numbers(std::string_view k, std::vector<double>& v, const Range&) override {
    out_[std::string(k)] = v;
  }

 private:
  nlohmann::json& out_;
};

}  // namespace

std::vector<std::string> param_keys(AnyParams p) {
  KeyCollector c;
  p.fields(c);
  return std::move(c.keys);
}

void read_fields(const Object& o, AnyParams& p) {
  Reader r(o);
  p.fields(r);
}

void check_param_keys(const Object& o, AnyParams p, std::span<const std::string_view> before,
                      std::span<const std::string_view> after,
                      std::span<const std::string_view> foreign, std::string_view owner) {
  const std::vector<std::string> keys = param_keys(std::move(p));
  std::vector<std::string_view> allowed(before.begin(), before.end());
  allowed.insert(allowed.end(), keys.begin(), keys.end());
  allowed.insert(allowed.end(), after.begin(), after.end());
  o.check_keys(allowed, foreign, owner);
}

void write_params(AnyParams p, nlohmann::json& out) {
  Writer w(out);
  p.fields(w);
}

}  // namespace sgfpt::io::detail
