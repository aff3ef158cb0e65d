// Descriptors shared by test_descriptor.cpp (parser level) and test_cli_errors.cpp (CLI level):
// a valid base (docs/model.md §9's example) and a table of bad mutations of it, each with the JSON
// pointer the error must name.
#pragma once

#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sgfpt::descriptor_cases {

using nlohmann::json;

// After docs/model.md §9's example descriptor (A, metrics.from, the tuner and the description differ).
inline json base_descriptor() {
  return json::parse(R"({
    "name": "fully_soft_adaptive",
    "description": "free text",
    "duration": 10.0,
    "plant": {"m": 0.5, "L": 1.5, "g": 9.81},
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2, "phase": 0}]},
                   "q2": {"offset": 0.0, "terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "kinematics": {"lambda": 4.0},
    "controller": {
      "period": 1e-3,
      "response": "end_of_cycle",
      "model": {"kind": "fully_soft", "m": 1.0, "L": 1.0, "g": 10.0, "h_const": [1.0, 1.0],
                "fuzzy": {"sin": {"membership": "triangle", "rules": 9, "range": [-3.141592653589793, 3.141592653589793]},
                          "cos": {"membership": "triangle", "rules": 9, "range": [-3.141592653589793, 3.141592653589793]}}},
      "adaptation": {"kind": "sgfpt", "mode": "mimo", "A": -4.0, "threshold": 1e-12,
                     "sigmoid": {"kind": "atanh_tanh", "D": 0.3},
                     "scaling": [1.0, 1.0],
                     "tuner": {"kind": "forgetting_buffer", "beta": 0.9}}
    },
    "integrator": {"kind": "euler", "step": 1e-4},
    "metrics": {"from": 0.0},
    "output": {"every": 1}
  })");
}

// Only the required fields (docs/model.md §9), with the paper-suite trajectory (docs/model.md §2).
inline json minimal_descriptor() {
  return json::parse(R"({
    "name": "minimal",
    "duration": 10,
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "controller": {"model": {"kind": "affine"}},
    "integrator": {"kind": "euler"}
  })");
}

struct BadCase {
  std::string name;                     // a GoogleTest-safe identifier
  std::function<void(json&)> mutate;    // applied to base_descriptor()
  std::string pointer;                  // one issue must name exactly this pointer
  std::string message;                  // ... and its message must contain this
};

// GoogleTest prints a parameter by its name.
inline void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

inline void set_at(json& j, const std::string& path, json value) {
  j[json::json_pointer(path)] = std::move(value);
}

inline void erase_at(json& j, const std::string& path) {
  const json::json_pointer p(path);
  j[p.parent_pointer()].erase(p.back());
}

inline BadCase set_case(std::string name, std::string path, json value, std::string pointer,
                        std::string message) {
  return {std::move(name), [path, value](json& j) { set_at(j, path, value); }, std::move(pointer),
          std::move(message)};
}

inline BadCase erase_case(std::string name, std::string path, std::string message) {
  return {std::move(name), [path](json& j) { erase_at(j, path); }, path, std::move(message)};
}

// A file of tests/data/fuzzy (absolute, so that it does not depend on the descriptor's place).
inline std::string fuzzy_data(const std::string& name) {
  return std::string(SGFPT_SOURCE_DIR) + "/tests/data/fuzzy/" + name;
}

inline std::vector<BadCase> bad_cases() {
  const std::string adaptation = "/controller/adaptation";
  const std::string sigmoid = adaptation + "/sigmoid";
  const std::string tuner = adaptation + "/tuner";
  const std::string sin = "/controller/model/fuzzy/sin";
  const double inf = std::numeric_limits<double>::infinity();
  const auto rfpt = [](json& j) {
    j["controller"]["adaptation"] = {{"kind", "rfpt"}, {"tuner", {{"kind", "none"}}}};
  };
  return {
      // unknown keys, with and without a suggestion
      set_case("UnknownTopKey", "/duraton", 10, "/duraton", "did you mean 'duration'?"),
      {"UnknownNestedKey",
       [](json& j) { j["kinematics"] = {{"lamda", 4.0}}; }, "/kinematics/lamda",
       "unknown key 'lamda'; did you mean 'lambda'?"},
      set_case("UnknownDeepKey", tuner + "/betta", 0.9, tuner + "/betta", "did you mean 'beta'?"),
      set_case("UnknownKeyNoSuggestion", "/plant/mass_of_link", 1, "/plant/mass_of_link",
               "unknown key 'mass_of_link'"),
      // wrong types
      set_case("DurationString", "/duration", "10", "/duration", "expected a number"),
      set_case("NameNumber", "/name", 5, "/name", "expected a string"),
      set_case("HConstThreeNumbers", "/controller/model/h_const", {1, 1, 1},
               "/controller/model/h_const", "expected an array of 2 numbers"),
      set_case("InitialQScalar", "/initial_state/q", 0.95, "/initial_state/q",
               "expected an array of 2 numbers"),
      set_case("TermsNotArray", "/trajectory/q1/terms", json::object(), "/trajectory/q1/terms",
               "expected an array"),
      set_case("PlantNotObject", "/plant", {0.5, 1.5}, "/plant", "expected an object"),
      set_case("BooleanForA", adaptation + "/A", true, adaptation + "/A",
               "expected a number, got a boolean"),
      set_case("BooleanForRules", sin + "/rules", false, sin + "/rules", "expected an integer"),
      set_case("HugeNumberAsString", "/plant/m", "1e400", "/plant/m", "expected a number"),
      set_case("InfinitePlantG", "/plant/g", inf, "/plant/g", "expected a"),
      // integrator step and controller period (docs/model.md §6)
      set_case("StepNegative", "/integrator/step", -1e-4, "/integrator/step", "> 0"),
      set_case("StepZero", "/integrator/step", 0.0, "/integrator/step", "> 0"),
      set_case("PeriodNotMultipleOfStep", "/integrator/step", 3e-4, "/integrator/step",
               "integer multiple"),
      set_case("StepLargerThanPeriod", "/integrator/step", 2e-3, "/integrator/step",
               "must not exceed the period"),
      set_case("PeriodZero", "/controller/period", 0, "/controller/period", "> 0"),
      // out of range
      set_case("LambdaZero", "/kinematics/lambda", 0.0, "/kinematics/lambda", "> 0"),
      set_case("LambdaNegative", "/kinematics/lambda", -4.0, "/kinematics/lambda", "> 0"),
      set_case("PlantLengthZero", "/plant/L", 0, "/plant/L", "> 0"),
      set_case("DurationZero", "/duration", 0, "/duration", "> 0"),
      set_case("DurationBelowPeriod", "/duration", 5e-4, "/duration", "shorter than one"),
      set_case("OneRule", sin + "/rules", 1, sin + "/rules", "in [2, 100000]"),
      set_case("TooManyRules", sin + "/rules", 100001, sin + "/rules", "in [2, 100000]"),
      set_case("FractionalRules", sin + "/rules", 9.5, sin + "/rules", "expected an integer"),
      set_case("EmptyRange", "/controller/model/fuzzy/cos/range", {1.0, 1.0},
               "/controller/model/fuzzy/cos/range", "empty"),
      set_case("ReversedRange", sin + "/range", {3.0, -3.0}, sin + "/range", "reversed"),
      set_case("SigmaWithTriangle", sin + "/sigma", 0.3, sin + "/sigma",
               "applies only to membership 'gaussian'"),
      set_case("SigmaZeroGaussian", sin, {{"membership", "gaussian"}, {"sigma", 0}},
               sin + "/sigma", "> 0"),
      set_case("OmegaNegative", "/trajectory/q1/terms/0/omega", -1.2,
               "/trajectory/q1/terms/0/omega", ">= 0"),
      set_case("ScalingNegative", adaptation + "/scaling", {1.0, -1.0}, adaptation + "/scaling/1",
               "> 0"),
      set_case("ThresholdNegative", adaptation + "/threshold", -1e-12, adaptation + "/threshold",
               ">= 0"),
      set_case("BetaAboveOne", tuner + "/beta", 1.5, tuner + "/beta", "in [0, 1]"),
      set_case("DecreaseZero", tuner + "/decrease", 0, tuner + "/decrease", "in (0, 1]"),
      set_case("IncreaseBelowOne", tuner + "/increase", 0.5, tuner + "/increase", ">= 1"),
      {"AlphaMaxBelowAlphaMin",
       [tuner](json& j) {
         set_at(j, tuner + "/alpha_min", 0.5);
         set_at(j, tuner + "/alpha_max", {0.1, 2.0});
       },
       tuner + "/alpha_max", "must be >= alpha_min"},
      set_case("OutputEveryZero", "/output/every", 0, "/output/every", "in [1, 2147483647]"),
      set_case("MetricsFromNegative", "/metrics/from", -1.0, "/metrics/from", ">= 0"),
      // missing required fields
      erase_case("MissingName", "/name", "required key 'name' is missing"),
      set_case("EmptyName", "/name", "", "/name", "non-empty"),
      erase_case("MissingDuration", "/duration", "required key 'duration'"),
      erase_case("MissingTrajectory", "/trajectory", "required key 'trajectory'"),
      erase_case("MissingTrajectoryQ2", "/trajectory/q2", "required key 'q2'"),
      erase_case("MissingAmplitude", "/trajectory/q2/terms/0/amplitude", "required key"),
      erase_case("MissingModelKind", "/controller/model/kind", "required key 'kind'"),
      erase_case("MissingIntegratorKind", "/integrator/kind", "required key 'kind'"),
      // enumerations
      set_case("BadModelKind", "/controller/model/kind", "sofft", "/controller/model/kind",
               "did you mean 'soft'?"),
      set_case("BadAdaptationKind", adaptation + "/kind", "sgfp", adaptation + "/kind",
               "expected one of none, sgfpt, rfpt"),
      set_case("BadMode", adaptation + "/mode", "MIMO", adaptation + "/mode",
               "did you mean 'mimo'?"),
      set_case("BadResponse", "/controller/response", "end", "/controller/response",
               "expected one of end_of_cycle, start_of_cycle, mean"),
      set_case("BadTunerKind", tuner + "/kind", "forgetting", tuner + "/kind",
               "expected one of none, forgetting_buffer"),
      set_case("BadIntegratorKind", "/integrator/kind", "rk5", "/integrator/kind",
               "did you mean 'rk4'?"),
      set_case("CvodeRtolZero", "/integrator", {{"kind", "cvode"}, {"rtol", 0.0}},
               "/integrator/rtol", "expected"),
      set_case("CvodeAtolNegative", "/integrator", {{"kind", "cvode"}, {"atol", -1e-9}},
               "/integrator/atol", "expected"),
      set_case("CvodeTakesNoStep", "/integrator", {{"kind", "cvode"}, {"step", 1e-4}},
               "/integrator/step", "does not apply to integrator 'cvode'"),
      set_case("CvodeBadMethod", "/integrator", {{"kind", "cvode"}, {"method", "adam"}},
               "/integrator/method", "did you mean 'adams'?"),
      set_case("CvodeMaxStepsZero", "/integrator", {{"kind", "cvode"}, {"max_steps", 0}},
               "/integrator/max_steps", "expected"),
      set_case("ArkodeUnknownTable", "/integrator", {{"kind", "arkode"}, {"table", "DOPRI5"}},
               "/integrator/table", "unknown explicit Butcher table"),
      set_case("ArkodeAdaptiveWithoutEmbedding", "/integrator",
               {{"kind", "arkode"}, {"table", "ARKODE_KNOTH_WOLKE_3_3"}}, "/integrator/table",
               "no embedded method"),
      set_case("ArkodeFixedStepNotDividingPeriod", "/integrator",
               {{"kind", "arkode"}, {"step", 3e-4}}, "/integrator/step", "integer multiple"),
      set_case("ArkodeTakesNoMethod", "/integrator", {{"kind", "arkode"}, {"method", "bdf"}},
               "/integrator/method", "does not apply to integrator 'arkode'"),
      set_case("BadSigmoidKind", sigmoid + "/kind", "atanh", sigmoid + "/kind",
               "expected one of atanh_tanh, tanh_generated, stretched, generated"),
      set_case("BadGenerator", sigmoid, {{"kind", "generated"}, {"g", "sigmoid"}},
               sigmoid + "/g", "expected one of tanh, logistic, algebraic, atan"),
      set_case("BadMembership", sin + "/membership", "gausian", sin + "/membership",
               "did you mean 'gaussian'?"),
      // keys of another kind
      {"RfptWithSigmoid",
       [rfpt](json& j) {
         rfpt(j);
         j["controller"]["adaptation"]["sigmoid"] = {{"kind", "atanh_tanh"}};
       },
       sigmoid, "'sigmoid' does not apply to adaptation kind 'rfpt'"},
      set_case("SgfptWithRfptGain", adaptation + "/K", 1e5, adaptation + "/K",
               "'K' does not apply to adaptation kind 'sgfpt'"),
      set_case("AtanhTanhWithK", sigmoid + "/K", 0.5, sigmoid + "/K",
               "'K' does not apply to sigmoid kind 'atanh_tanh'"),
      // sigmoids
      set_case("StretchedMissingFields", sigmoid, {{"kind", "stretched"}, {"B", 1.0}, {"a", 1.0}},
               sigmoid + "/b", "required key 'b'"),
      set_case("StretchedNonPositiveA", sigmoid,
               {{"kind", "stretched"}, {"B", 1.0}, {"a", 0.0}, {"b", 1.0}, {"K", 0.0}},
               sigmoid + "/a", "> 0"),
      // F(x) = B tanh(a (x + b)) + K with B = -3, a = 1, b = 1, K = -1.1:
      // F'(x) = B a sech^2(a (x + b)) < 0 everywhere, so F(x) - x is strictly decreasing and
      // there is exactly one fixed point x*. F(-1) - (-1) = -0.1 < 0 and
      // F(-1.1) - (-1.1) = -3 tanh(-0.1) - 1.1 + 1.1 = 0.299 > 0, so x* is in (-1.1, -1) and
      // |x* + 1| < 0.1, hence |F'(x*)| = 3 sech^2(x* + 1) > 3 sech^2(0.1) = 2.97 > 1.
      // fuzzy systems from files (issue 7): every problem at .../file, exit 2 from the CLI
      set_case("FuzzyFileNotFoundAbsolute", sin, {{"file", "/nonexistent/sgfpt/mu_s.fll"}}, sin + "/file",
               "No such file"),
      set_case("FuzzyFileUnknownExtension", sin, {{"file", fuzzy_data("README.md")}},
               sin + "/file", "expected a fuzzylite .fll or a MATLAB .fis file"),
      set_case("FuzzyFileParseFailure", sin, {{"file", fuzzy_data("bad_parse.fll")}},
               sin + "/file", "cannot parse"),
      set_case("FuzzyFileTwoInputs", sin, {{"file", fuzzy_data("two_inputs.fll")}},
               sin + "/file", "has 2 input variables and 1 output variable"),
      set_case("FuzzyFileNoVariables", "/controller/model/fuzzy/cos",
               {{"file", fuzzy_data("no_variables.fis")}}, "/controller/model/fuzzy/cos/file",
               "exactly one input and one output"),
      set_case("FuzzyFileNotReady", sin, {{"file", fuzzy_data("not_ready.fll")}}, sin + "/file",
               "not ready: Output variable <y> has no defuzzifier"),
      // what fuzzylite accepts silently (or only logs on stdout): each an error at .../file
      set_case("FuzzyFileRuleWithMissingTerm", sin, {{"file", fuzzy_data("missing_term_rule.fll")}},
               sin + "/file", "missing_term_rule.fll:12: rule 'if x is b then y is c' is invalid"),
      set_case("FuzzyFileTermWithoutParameters", sin,
               {{"file", fuzzy_data("term_without_parameters.fll")}}, sin + "/file",
               "term_without_parameters.fll:4: term 'a' (Triangle) of input variable 'x' has "
               "parameters 'nan nan nan'"),
      set_case("FuzzyFisTermWithoutParameters", sin,
               {{"file", fuzzy_data("term_without_parameters.fis")}}, sin + "/file",
               "term_without_parameters.fis"),
      set_case("FuzzyFileNanRange", sin, {{"file", fuzzy_data("nan_range.fll")}}, sin + "/file",
               "nan_range.fll:3: input variable 'x' has range [nan, inf]; expected finite numbers"),
      set_case("FuzzyFileUnknownDefuzzifier", sin, {{"file", fuzzy_data("unknown_defuzzifier.fll")}},
               sin + "/file", "WeightedAverag"),
      set_case("FuzzyFileNotString", sin, {{"file", 9}}, sin + "/file", "expected a string"),
      set_case("FuzzyFileWithPartitionRules", sin, {{"file", fuzzy_data("mamdani.fll")}, {"rules", 9}},
               sin + "/rules", "does not apply to a fuzzy system read from a file"),
      set_case("FuzzyPartitionWithFile", sin, {{"rules", 9}, {"membership", "triangle"}, {"file", 1}},
               sin + "/file", "expected a string"),
      set_case("NoContractiveFixedPoint", sigmoid,
               {{"kind", "stretched"}, {"B", -3.0}, {"a", 1.0}, {"b", 1.0}, {"K", -1.1}}, sigmoid,
               "no contractive fixed point"),
  };
}

}  // namespace sgfpt::descriptor_cases
