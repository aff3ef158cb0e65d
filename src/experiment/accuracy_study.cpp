// Loading a study file and writing the resolved study back (study.json); see accuracy.hpp.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "experiment/accuracy.hpp"
#include "experiment/descriptor_reader.hpp"
#include "experiment/resolved.hpp"

namespace sgfpt::experiment {

using nlohmann::json;
namespace fs = std::filesystem;

AccuracyStudy load_study(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(file, ec))
    throw DescriptorError({{"", "cannot read '" + file.string() + "': " +
                                    (in ? std::string("it is a directory") : std::strerror(errno))}});
  std::ostringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = detail::parse_strict(text.str());
  } catch (const json::exception& e) {
    throw DescriptorError({{"", file.string() + ": invalid JSON: " + e.what()}});
  }
  return parse_study(j, file.has_parent_path() ? file.parent_path() : fs::path("."));
}

json to_json(const AccuracyStudy& s) {
  json candidates = json::array();
  for (const AccuracyCandidate& c : s.candidates) {
    ExperimentConfig e = s.experiment;
    e.integrator = c.runs.front();
    json j = to_json(e)["integrator"];
    j.erase(c.fixed_step ? "step" : "rtol");
    j["label"] = c.label;
    j[c.fixed_step ? "steps" : "rtols"] = c.settings;
    candidates.push_back(j);
  }
  ExperimentConfig e = s.experiment;
  e.integrator = s.reference;
  json modes = json::array();
  for (AccuracyMode m : s.modes) modes.push_back(to_string(m));
  json out = {{"name", s.name},
              {"experiment", to_json(s.experiment)},
              {"reference", to_json(e)["integrator"]},
              {"candidates", candidates},
              {"modes", modes}};
  if (!s.description.empty()) out["description"] = s.description;
  return out;
}

}  // namespace sgfpt::experiment
