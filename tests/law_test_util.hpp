// Helpers of the baseline laws' and the loop's tests (test_laws*.cpp, test_loop.cpp): the paper's
// pendulum with a law's keys, a run into a table of rows, the issues of a descriptor.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/simulation.hpp>

namespace law_test {

using namespace sgfpt;
using nlohmann::json;

// The paper's pendulum and trajectory, started off it, with a baseline law.
inline json pendulum_with(const json& law) {
  json j = json::parse(R"({
    "name": "baseline",
    "duration": 4.0,
    "plant": {"m": 0.5, "L": 1.5, "g": 9.81},
    "trajectory": {"q1": {"offset": 0.9, "terms": [{"amplitude": 0.3, "omega": 1.2}]},
                   "q2": {"terms": [{"amplitude": 0.5, "omega": 0.9}]}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.0, 0.0]},
    "controller": {"period": 1e-3, "model": {"kind": "analytic"}},
    "integrator": {"kind": "rk4", "step": 2.5e-4}
  })");
  for (const auto& [k, v] : law.items()) j["controller"][k] = v;
  return j;
}

struct Table final : RowSink {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // t first
  void row(const Row& r) override {
    std::vector<double> v{r.t};
    v.insert(v.end(), r.values.begin(), r.values.end());
    rows.push_back(std::move(v));
  }
  double at(std::size_t i, const std::string& column) const {
    const auto it = std::find(header.begin(), header.end(), column);
    EXPECT_NE(it, header.end()) << column;
    return rows[i][static_cast<std::size_t>(it - header.begin())];
  }
};

struct Outcome {
  RunSummary summary;
  Table table;
};

// The run of descriptor j; with `open_loop`, driven by those recorded torques instead of its law.
inline Outcome run(const json& j, std::span<const double> open_loop = {}) {
  Simulation sim(io::parse_descriptor(j));
  Outcome o;
  o.table.header = sim.header();
  if (!open_loop.empty()) sim.drive_open_loop(open_loop);
  o.summary = sim.run(&o.table);
  return o;
}

inline std::vector<io::Issue> issues_of(const json& j) {
  try {
    io::parse_descriptor(j);
  } catch (const io::DescriptorError& e) {
    return e.issues();
  }
  return {};
}

inline bool has_issue(const json& j, const std::string& pointer, const std::string& text) {
  for (const io::Issue& i : issues_of(j))
    if (i.pointer == pointer && i.message.find(text) != std::string::npos) return true;
  return false;
}

// The nominal trajectory of pendulum_with, analytically.
struct Nominal {
  double q[2], dq[2], ddq[2];
  explicit Nominal(double t) {
    q[0] = 0.9 + 0.3 * std::sin(1.2 * t);
    dq[0] = 0.3 * 1.2 * std::cos(1.2 * t);
    ddq[0] = -0.3 * 1.44 * std::sin(1.2 * t);
    q[1] = 0.5 * std::sin(0.9 * t);
    dq[1] = 0.5 * 0.9 * std::cos(0.9 * t);
    ddq[1] = -0.5 * 0.81 * std::sin(0.9 * t);
  }
};

}  // namespace law_test
