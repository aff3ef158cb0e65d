// Loading a study file and writing the resolved study back (study.json); see accuracy.hpp.
#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/resolved.hpp>

namespace sgfpt::accuracy {
using namespace sgfpt::io;  // the layer below
using io::to_json;  // beside this layer's own to_json
using io::to_string;  // beside this layer's own to_string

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

}  // namespace sgfpt::accuracy
