// The CVODE reference of the paper runs is self-consistent (issue 3, SPEC 12): tightening its
// rtol 100x changes q at the control instants by less than 1e-9. The reference is the one the
// committed studies use (experiments/studies/*.accuracy.json).
//
// Which runs, and why: closed loop, the check holds for a non-adaptive paper run and for an
// adaptive one with the forgetting-buffer tuner switched off. With the tuner on it cannot hold:
// the tuner's sign test (b < 0 → decrease α, SPEC 4.4) is discontinuous, so a change of 1e-12
// in the state can flip one decision and move the closed-loop trajectory by ~1e-5 rad; the
// last test pins that down so that the caveat in results/accuracy/README.md stays true.
// Open loop (the plant under the reference's recorded Q_k) measures integration alone, so it
// holds for any paper run, adaptive with tuner included.
#include <string>

#include <gtest/gtest.h>

#include "experiment/accuracy.hpp"
#include "experiment/descriptor.hpp"

namespace {

namespace ex = sgfpt::experiment;
using sgfpt::ExperimentConfig;
using sgfpt::IntegratorConfig;

const std::string kRoot = SGFPT_SOURCE_DIR;

ExperimentConfig paper(const std::string& name) {
  return ex::load_descriptor(kRoot + "/experiments/paper/" + name + ".json");
}

IntegratorConfig studies_reference() {
  return ex::load_study(kRoot + "/experiments/studies/fully_soft_adaptive.accuracy.json").reference;
}

// max_k ||q_tight,k − q_ref,k||∞, closed loop or open loop under the reference's Q_k.
double self_convergence(const ExperimentConfig& c, bool open_loop) {
  const IntegratorConfig ref = studies_reference();
  IntegratorConfig tight = ref;
  tight.rtol /= ex::kSelfConvergenceFactor;
  const ex::Trajectory r = ex::simulate(c, ref, nullptr);
  EXPECT_TRUE(r.ok()) << r.summary.message;
  const ex::Trajectory t = ex::simulate(c, tight, open_loop ? &r.Q : nullptr);
  EXPECT_TRUE(t.ok()) << t.summary.message;
  const auto e = ex::compare(t, r);
  EXPECT_TRUE(e.has_value());
  return e ? e->max : 1.0;
}

TEST(ReferenceSelfConvergence, TheStudiesUseCvodeAdams) {
  const IntegratorConfig ref = studies_reference();
  EXPECT_EQ(ref.kind, sgfpt::IntegratorKind::cvode);
  EXPECT_EQ(ref.method, sgfpt::CvodeMethod::adams);
}

TEST(ReferenceSelfConvergence, ClosedLoopNonAdaptivePaperRun) {
  EXPECT_LT(self_convergence(paper("fully_soft_nonadaptive"), false), 1e-9);
}

TEST(ReferenceSelfConvergence, ClosedLoopAdaptivePaperRunWithTheTunerOff) {
  ExperimentConfig c = paper("fully_soft_adaptive");
  c.controller.adaptation.tuner.kind = sgfpt::TunerKind::none;
  EXPECT_LT(self_convergence(c, false), 1e-9);
}

TEST(ReferenceSelfConvergence, OpenLoopAdaptivePaperRunWithTheTuner) {
  EXPECT_LT(self_convergence(paper("fully_soft_adaptive"), true), 1e-9);
}

// Documents the caveat rather than a requirement: with the tuner on, closed loop, the
// reference does not self-converge (measured ~1e-5 rad on fully_soft_adaptive).
TEST(ReferenceSelfConvergence, ClosedLoopWithTheTunerIsNotConverged) {
  EXPECT_GT(self_convergence(paper("fully_soft_adaptive"), false), 1e-8);
}

}  // namespace
