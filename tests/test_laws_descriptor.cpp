// The baseline laws' descriptors (docs/model.md §15, docs/descriptor.md): defaults, the resolved
// descriptor, the paper's models accepted, and every misuse named at its pointer.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/resolved.hpp>

#include "law_test_util.hpp"

using namespace law_test;

TEST(Laws, SlidingModeAcceptsThePapersFullySoftModel) {
  json j = pendulum_with({{"law", "sliding_mode"}});
  j["controller"]["model"] = {{"kind", "fully_soft"}};
  const Outcome o = run(j);
  EXPECT_EQ(o.summary.status, RunStatus::ok) << o.summary.message;
  EXPECT_LT(o.summary.max_abs_error[0], 0.1);
}

TEST(Laws, ResolvedDescriptorRepeatsTheRun) {
  for (const json& law : {json{{"law", "slotine_li"}, {"gamma", {1.0, 2.0}}},
                          json{{"law", "sliding_mode"}, {"K", {1.0, 2.0}}}}) {
    const ExperimentConfig c = io::parse_descriptor(pendulum_with(law));
    const json resolved = io::to_json(c);
    EXPECT_EQ(io::parse_descriptor(resolved), c) << resolved.dump();
    EXPECT_FALSE(resolved["controller"].contains("adaptation"));
    EXPECT_FALSE(resolved.contains("kinematics"));
    if (law["law"] == "slotine_li") {
      EXPECT_EQ(resolved["controller"]["KD"], json({100.0, 100.0}));
      EXPECT_EQ(resolved["controller"]["theta0"], json({1.0, 10.0}));
      EXPECT_EQ(resolved["controller"]["lambda"], 20.0);
    } else {
      EXPECT_EQ(resolved["controller"]["phi"], 0.05);
    }
  }
}

TEST(Laws, ThetaZeroDefaultsToTheModelsTheta) {
  json j = pendulum_with({{"law", "slotine_li"}, {"gamma", {1.0, 1.0}}});
  j["controller"]["model"] = {{"kind", "exact"}};
  const json r = io::to_json(io::parse_descriptor(j));
  EXPECT_EQ(r["controller"]["theta0"], json({0.5 * 1.5 * 1.5, 0.5 * 9.81 * 1.5}));
  j["controller"]["model"] = {{"kind", "fully_soft"}, {"m", 2.0}, {"L", 0.5}, {"g", 9.0}};
  const json f = io::to_json(io::parse_descriptor(j));
  EXPECT_EQ(f["controller"]["theta0"], json({2.0 * 0.25, 2.0 * 9.0 * 0.5}));
}

TEST(Laws, MisuseNamesThePointer) {
  const json sl = {{"law", "slotine_li"}, {"gamma", {1.0, 1.0}}};
  const json sm = {{"law", "sliding_mode"}};
  auto with = [](json law, const std::string& key, json value) {
    json j = pendulum_with(law);
    j["controller"][key] = std::move(value);
    return j;
  };
  EXPECT_TRUE(has_issue(pendulum_with({{"law", "slotine_li"}}), "/controller/gamma", "required"));
  EXPECT_TRUE(has_issue(with(sl, "gamma", {1.0, 2.0, 3.0}), "/controller/gamma", "array of 2"));
  EXPECT_TRUE(has_issue(with(sl, "gamma", {1.0, 0.0}), "/controller/gamma/1", "> 0"));
  EXPECT_TRUE(has_issue(with(sl, "theta0", {1.0}), "/controller/theta0", "array of 2"));
  EXPECT_TRUE(has_issue(with(sl, "KD", {1.0, 2.0, 3.0}), "/controller/KD", "array of 2"));
  EXPECT_TRUE(has_issue(with(sl, "KD", {1.0, -2.0}), "/controller/KD/1", ">= 0"));
  EXPECT_TRUE(has_issue(with(sl, "lambda", 0.0), "/controller/lambda", "> 0"));
  EXPECT_TRUE(has_issue(with(sl, "adaptation", {{"kind", "sgfpt"}}), "/controller/adaptation",
                        "does not apply"));
  EXPECT_TRUE(has_issue(with(sm, "response", "mean"), "/controller/response", "does not apply"));
  EXPECT_TRUE(has_issue(with(sm, "K", {1.0}), "/controller/K", "array of 2"));
  EXPECT_TRUE(has_issue(with(sm, "phi", 0.0), "/controller/phi", "> 0"));
  EXPECT_TRUE(has_issue(with(sm, "gamma", {1.0, 1.0}), "/controller/gamma", "unknown key"));
  EXPECT_TRUE(has_issue(with(sm, "lamda", 3.0), "/controller/lamda", "lambda"));
  json k = pendulum_with(sm);
  k["kinematics"] = {{"lambda", 4.0}};
  EXPECT_TRUE(has_issue(k, "/kinematics", "does not apply"));
  json bad_model = pendulum_with(sl);
  bad_model["controller"]["model"] = {{"kind", "sigmoidal"}};
  EXPECT_TRUE(has_issue(bad_model, "/controller/model/kind", "expected"));
}

TEST(Laws, AMisspelledLawIsTheOnlyIssue) {
  // Its keys belong to the law meant: not reported as unknown to fpt besides the law's name.
  json j = pendulum_with({{"law", "slotine-li"}, {"gamma", {1.0, 1.0}}, {"KD", {1.0, 1.0}},
                          {"lambda", 5.0}, {"K", {1.0, 1.0}}, {"phi", 0.1}});
  const std::vector<io::Issue> issues = issues_of(j);
  ASSERT_EQ(issues.size(), 1u) << issues.back().pointer << ": " << issues.back().message;
  EXPECT_EQ(issues[0].pointer, "/controller/law");
  EXPECT_NE(issues[0].message.find("did you mean 'slotine_li'"), std::string::npos) << issues[0].message;
  j["controller"]["law"] = "pid";
  j["controller"]["gain"] = 1.0;  // a key of no law is still unknown
  EXPECT_TRUE(has_issue(j, "/controller/gain", "unknown key"));
}
