// Reading of /controller/model/fuzzy/{sin, cos}: built-in partitions and fuzzy files.
#include <sgfpt/io/descriptor_fuzzy.hpp>

#include <cmath>

#include <string>
#include <string_view>

#include <sgfpt/fuzzy/fuzzy_system.hpp>
#include <sgfpt/fuzzy_io/fuzzy_file.hpp>
#include <sgfpt/io/model_files.hpp>

namespace sgfpt::io::detail {
using namespace sgfpt::fuzzy_io;  // the layer below

namespace {

constexpr std::string_view kPartitionKeys[] = {"membership", "rules", "range", "sigma"};
constexpr std::string_view kFileKeys[] = {"file"};

void read_partition(const Object& o, FuzzyPartition& p) {
  o.check_keys(kPartitionKeys, kFileKeys, "a built-in partition");
  const bool membership_ok = o.enumeration("membership", p.membership);
  // At most 1e5 rules: a partition is built per simulation, so the bound keeps that cheap.
  const bool rules_ok = o.integer("rules", p.rules, Range{2.0, 100000.0});
  bool range_ok = o.pair("range", p.range);
  if (range_ok && !(p.range[0] < p.range[1])) {
    o.issues().add(o.at("range"), std::string("expected a range [lo, hi] with lo < hi, got ") +
                                      (p.range[0] == p.range[1] ? "an empty" : "a reversed") +
                                      " range [" + number_text(p.range[0]) + ", " +
                                      number_text(p.range[1]) + "]");
    range_ok = false;
  }
  p.sigma = 0.0;
  if (!membership_ok) return;
  if (p.membership != Membership::gaussian) {
    if (o.has("sigma")) {
      o.issues().add(o.at("sigma"), "'sigma' applies only to membership 'gaussian', not '" +
                                        std::string(name_of(p.membership)) + "'");
    }
    return;
  }
  if (rules_ok && range_ok) p.sigma = (p.range[1] - p.range[0]) / (p.rules - 1) / 2.0;
  if (!o.has("sigma") && rules_ok && range_ok && !(std::isfinite(p.sigma) && p.sigma > 0.0)) {
    o.issues().add(o.at("range"), "the default sigma (half the node spacing) of this range is " +
                                      number_text(p.sigma) + "; give a wider range or a sigma");
    return;
  }
  o.number("sigma", p.sigma, positive);
}

void read_file(const Object& o, FuzzyPartition& p, const std::filesystem::path& base) {
  o.check_keys(kFileKeys, kPartitionKeys, "a fuzzy system read from a file");
  std::string given;
  if (!o.string("file", given)) return;
  if (given.empty()) {
    o.issues().add(o.at("file"), "expected the path of a .fll or .fis file, got \"\"");
    return;
  }
  // Resolved against the descriptor's directory, and kept absolute so that the resolved
  // descriptor (experiment.json) names the same file wherever it is read.
  std::error_code ec;
  const std::filesystem::path path =
      std::filesystem::absolute(base / std::filesystem::path(given), ec).lexically_normal();
  try {
    p.system = load_fuzzy_system(ec ? std::filesystem::path(given) : path);
  } catch (const FuzzyFileError& e) {
    o.issues().add(o.at("file"), e.what());
    return;
  }
  p.rules = p.system->compiled ? static_cast<int>(p.system->compiled->rules.size()) : 0;
  p.range = p.system->input_range;
  p.sigma = 0.0;
}

}  // namespace

void read_fuzzy_slot(const Object& o, FuzzyPartition& p, const std::filesystem::path& base) {
  if (o.has("file")) {
    read_file(o, p, base);
  } else {
    read_partition(o, p);
  }
}

}  // namespace sgfpt::io::detail
