// Loading a study file and writing the resolved study back (study.json); see accuracy.hpp.
#include "experiment/accuracy.hpp"
#include "experiment/input_file.hpp"
#include "experiment/resolved.hpp"

namespace sgfpt::experiment {

using nlohmann::json;
namespace fs = std::filesystem;

AccuracyStudy load_study(const fs::path& file) {
  const json j = read_json_file(file, "accuracy study");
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
