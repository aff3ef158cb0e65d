// Reading and validating accuracy-study files (accuracy.hpp). Every problem is an Issue at its
// JSON pointer into the study file; all are collected before throwing. Integrator settings are
// validated by parse_descriptor, as the experiment's /integrator.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <string_view>

#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/integrator_registry.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_reader.hpp>
#include <sgfpt/io/enum_names.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/resolved.hpp>

namespace sgfpt::accuracy {
using namespace sgfpt::io;  // the layer below
using io::to_json;  // beside this layer's own to_json
using io::to_string;  // beside this layer's own to_string
namespace {

using io::detail::pointer_token;
using io::detail::type_name;
using nlohmann::json;
namespace fs = std::filesystem;

const std::vector<std::string> kStudyKeys = {"name",      "description", "experiment",
                                             "reference", "candidates",  "modes"};
const std::vector<std::string> kModeNames = {"closed_loop", "open_loop"};

// A kind that always takes a fixed step (arkode takes one only when given a "step").
bool is_fixed_kind(const std::string& kind) {
  const IntegratorEntry* e = find_integrator(kind);
  return e != nullptr && e->fixed_step(e->default_params()).has_value();
}

std::string default_label(const IntegratorConfig& i) {
  if (const CvodeParams* p = i.params.get<CvodeParams>())
    return p->method == CvodeParams::Method::adams ? "cvode_adams" : "cvode_bdf";
  if (const ArkodeParams* p = i.params.get<ArkodeParams>()) {
    std::string t = p->table.rfind("ARKODE_", 0) == 0 ? p->table.substr(7) : p->table;
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return "arkode_" + t + (p->fixed_step ? "_fixed" : "");
  }
  return i.kind;
}

struct Reader {
  fs::path dir;
  std::vector<Issue> issues;
  json base;  // the resolved experiment, whose /integrator each setting replaces
  fs::path base_dir;  // what relative paths inside the experiment start from
  fs::path experiment_file;  // the experiment's file, when named by path

  void add(std::string pointer, std::string message) {
    for (const Issue& i : issues)
      if (i.pointer == pointer && i.message == message) return;  // once per ladder, not per rung
    issues.push_back({std::move(pointer), std::move(message)});
  }

  void check_keys(const json& o, const std::string& ptr, const std::vector<std::string>& allowed) {
    for (const auto& [key, value] : o.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string hint = did_you_mean(key, allowed);
      add(ptr + "/" + pointer_token(key),
          "unknown key '" + key + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
  }

  bool experiment(const json& v, ExperimentConfig& c) {
    try {
      if (v.is_string()) {
        const fs::path given = v.get<std::string>();
        const fs::path file = given.is_absolute() ? given : dir / given;
        base_dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
        experiment_file = file;
        c = load_descriptor(file);
      } else if (v.is_object()) {
        base_dir = dir;
        try {
          c = parse_descriptor(v, base_dir);
        } catch (const DescriptorError& e) {
          for (const Issue& i : e.issues()) add("/experiment" + i.pointer, i.message);
          return false;
        }
      } else {
        add("/experiment", "expected a descriptor path (string, relative to the study file) or "
                           "an inline descriptor (object), got " + type_name(v));
        return false;
      }
    } catch (const DescriptorError& e) {  // a file: its issues point into that file
      for (const Issue& i : e.issues()) add("/experiment", to_string(i));
      return false;
    }
    base = to_json(c);
    return true;
  }

  // `integrator` as the experiment's /integrator; issues at /integrator/KEY move to
  // `ptr`/KEY, those of the ladder's key ("step" or "rtol") to `rung`.
  bool integrator(const json& integrator, const std::string& ptr, const std::string& ladder_key,
                  const std::string& rung, IntegratorConfig& out) {
    json j = base;
    j["integrator"] = integrator;
    try {
      out = parse_descriptor(j, base_dir).integrator;
      return true;
    } catch (const DescriptorError& e) {
      for (const Issue& i : e.issues()) {
        std::string p = i.pointer;
        if (p.rfind("/integrator", 0) != 0) {
          add(ptr, to_string(i));
          continue;
        }
        p = p.substr(std::strlen("/integrator"));
        add(!ladder_key.empty() && p == "/" + ladder_key ? rung : ptr + p, i.message);
      }
      return false;
    }
  }

  void reference(const json* v, IntegratorConfig& out) {
    json r = {{"kind", "cvode"}, {"method", "adams"}};
    if (v) {
      if (!v->is_object()) {
        add("/reference", "expected an integrator object, got " + type_name(*v));
        return;
      }
      r = *v;
      const json kind = r.value("kind", json());
      const bool sundials = kind == "cvode" || kind == "arkode";
      if (kind.is_string() && (is_fixed_kind(kind.get<std::string>()) || r.contains("step") ||
                               (!sundials && find_integrator(kind.get<std::string>())))) {
        add(r.contains("step") ? "/reference/step" : "/reference/kind",
            "the reference must be an adaptive SUNDIALS integrator (cvode, or arkode without a "
            "fixed step): it is checked by tightening its rtol 100x");
        return;
      }
      if (kind == "cvode" && !r.contains("method")) r["method"] = "adams";
    }
    if (!r.contains("rtol")) r["rtol"] = kReferenceRtol;
    if (!r.contains("atol")) r["atol"] = kReferenceAtol;
    integrator(r, "/reference", "", "", out);
  }

  void ladder(const json& c, const std::string& ptr, const std::string& key,
              AccuracyCandidate& out) {
    const json& l = c[key];
    const std::string lptr = ptr + "/" + key;
    if (!l.is_array() || l.empty()) {
      add(lptr, "expected a non-empty array of numbers, got " + json(l).dump());
      return;
    }
    for (std::size_t j = 0; j < l.size(); ++j) {
      throw_if_interrupted("while the study's ladders were read");  // a parse each: seconds for many
      const std::string rung = lptr + "/" + std::to_string(j);
      if (!l[j].is_number()) {
        add(rung, "expected a number, got " + type_name(l[j]));
        continue;
      }
      const double x = l[j].get<double>();
      if (std::find(out.settings.begin(), out.settings.end(), x) != out.settings.end()) {
        add(rung, "duplicate " + key.substr(0, key.size() - 1) + " " + io::detail::number_text(x));
        continue;
      }
      json integ = c;
      for (const char* drop : {"label", "steps", "rtols"}) integ.erase(drop);
      integ[key.substr(0, key.size() - 1)] = x;
      IntegratorConfig i;
      if (integrator(integ, ptr, key.substr(0, key.size() - 1), rung, i)) {
        out.settings.push_back(x);
        out.runs.push_back(i);
      }
    }
  }

  void candidate(const json& c, const std::string& ptr, AccuracyStudy& s) {
    if (!c.is_object()) {
      add(ptr, "expected a candidate object {\"kind\": ..., \"steps\" or \"rtols\": [...]}, got " +
                   type_name(c));
      return;
    }
    const json kind = c.value("kind", json());
    const bool has_steps = c.contains("steps"), has_rtols = c.contains("rtols");
    for (const char* single : {"step", "rtol"})
      if (c.contains(single))
        add(ptr + "/" + single, std::string("give a ladder \"") + single + "s\": [...] instead");
    AccuracyCandidate out;
    const std::vector<std::string> kinds = integrator_names();
    if (!kind.is_string() || std::find(kinds.begin(), kinds.end(), kind.get<std::string>()) ==
                                 kinds.end()) {
      json integ = c;  // let the descriptor rules say what is wrong with the kind
      for (const char* key : {"label", "steps", "rtols"}) integ.erase(key);
      IntegratorConfig unused;
      integrator(integ, ptr, "", "", unused);
      return;
    }
    bool ok = false;
    {
      const std::string k = kind.get<std::string>();
      const bool fixed = is_fixed_kind(k), adaptive = k == "cvode";
      if (!fixed && k != "cvode" && k != "arkode") {
        // A registered adaptive kind: the study's rtol ladder is SUNDIALS' rtol.
        add(ptr + "/kind", "integrator '" + k + "' is adaptive; an accuracy study's candidates "
                           "are fixed-step kinds, cvode and arkode");
      } else if ((fixed && !has_steps) || (adaptive && !has_rtols) ||
          (k == "arkode" && has_steps == has_rtols)) {
        add(ptr, "integrator '" + k + "' needs " +
                     (fixed ? std::string("a ladder \"steps\"")
                            : adaptive ? std::string("a ladder \"rtols\"")
                                       : std::string("either a ladder \"steps\" (fixed step) or "
                                                     "\"rtols\" (adaptive), not both")));
      } else if ((fixed && has_rtols) || (adaptive && has_steps)) {
        add(ptr + (fixed ? "/rtols" : "/steps"),
            "integrator '" + k + "' takes " + (fixed ? "\"steps\"" : "\"rtols\"") + ", not this");
      } else {
        ok = true;
      }
    }
    if (!ok) return;
    out.fixed_step = has_steps;
    if (has_steps || has_rtols) ladder(c, ptr, has_steps ? "steps" : "rtols", out);
    if (out.runs.empty() || out.runs.size() != out.settings.size()) return;
    out.label = default_label(out.runs.front());
    if (c.contains("label")) {
      static const std::regex safe("[A-Za-z0-9_.+-]+");
      const json& l = c["label"];
      if (!l.is_string() || !std::regex_match(l.get<std::string>(), safe)) {
        add(ptr + "/label", "expected a label of letters, digits and _ . + -, got " + l.dump());
        return;
      }
      out.label = l.get<std::string>();
    }
    for (const AccuracyCandidate& other : s.candidates)
      if (other.label == out.label)
        add(ptr + (c.contains("label") ? "/label" : ""),
            "label '" + out.label + "' names an earlier candidate too; give a distinct \"label\"");
    s.candidates.push_back(std::move(out));
  }

  void modes(const json* v, std::vector<AccuracyMode>& out) {
    if (!v) {
      out = {AccuracyMode::closed_loop, AccuracyMode::open_loop};
      return;
    }
    if (!v->is_array() || v->empty()) {
      add("/modes", "expected a non-empty array of \"closed_loop\", \"open_loop\"");
      return;
    }
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& m = (*v)[i];
      const std::string ptr = "/modes/" + std::to_string(i);
      const auto it = m.is_string() ? std::find(kModeNames.begin(), kModeNames.end(), m) : kModeNames.end();
      if (it == kModeNames.end()) {
        const std::string hint = m.is_string() ? did_you_mean(m, kModeNames) : "";
        add(ptr, "expected \"closed_loop\" or \"open_loop\", got " + m.dump() +
                     (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
        continue;
      }
      const auto mode = static_cast<AccuracyMode>(it - kModeNames.begin());
      if (std::find(out.begin(), out.end(), mode) != out.end()) add(ptr, "duplicate mode " + m.dump());
      else out.push_back(mode);
    }
  }
};

}  // namespace

const char* to_string(AccuracyMode m) {
  return m == AccuracyMode::closed_loop ? "closed_loop" : "open_loop";
}

AccuracyStudy parse_study(const json& j, const fs::path& dir) {
  Reader r{dir, {}, {}, dir, {}};
  AccuracyStudy s;
  if (!j.is_object()) throw DescriptorError({{"", "expected a study object, got " + type_name(j)}});
  r.check_keys(j, "", kStudyKeys);
  const json* name = j.contains("name") ? &j["name"] : nullptr;
  if (!name || !name->is_string() || name->get<std::string>().empty())
    r.add(name ? "/name" : "", name ? "expected a non-empty string" : "missing 'name' (a string)");
  else s.name = name->get<std::string>();
  if (j.contains("description")) {
    if (j["description"].is_string()) s.description = j["description"];
    else r.add("/description", "expected a string, got " + type_name(j["description"]));
  }
  const bool experiment_ok =
      j.contains("experiment") ? r.experiment(j["experiment"], s.experiment)
                               : (r.add("", "missing 'experiment' (a descriptor path or object)"), false);
  if (experiment_ok) {
    r.reference(j.contains("reference") ? &j["reference"] : nullptr, s.reference);
    if (!j.contains("candidates")) {
      r.add("", "missing 'candidates' (an array of integrators with ladders)");
    } else if (!j["candidates"].is_array() || j["candidates"].empty()) {
      r.add("/candidates", "expected a non-empty array of candidates, got " + j["candidates"].dump());
    } else {
      for (std::size_t i = 0; i < j["candidates"].size(); ++i)
        r.candidate(j["candidates"][i], "/candidates/" + std::to_string(i), s);
    }
  }
  r.modes(j.contains("modes") ? &j["modes"] : nullptr, s.modes);
  if (!r.issues.empty()) throw DescriptorError(std::move(r.issues));
  s.experiment.output_every = 1;  // every control instant is compared
  s.experiment_file = r.experiment_file;
  return s;
}

std::vector<fs::path> study_inputs(const AccuracyStudy& s) {
  std::vector<fs::path> inputs = input_files(s.experiment);
  if (!s.experiment_file.empty()) inputs.push_back(s.experiment_file);
  return inputs;
}

}  // namespace sgfpt::accuracy
