// One typed test suite over every integrator kind (issue 3; the shape of Drake's
// explicit_error_controlled_integrator_test): fixed-step kinds show their convergence order,
// adaptive kinds meet their tolerance, on two problems with a known solution:
//  * the harmonic oscillator y'' = −y (exact: cos t), through the generic interfaces (the
//    fixed-step templates on a callable, the SUNDIALS wrappers on an OdeSystem);
//  * the pendulum plant in open loop under a constant Q, through the Simulation exactly as an
//    accuracy study drives it, against CVODE at rtol 1e-13 (exact Q(t) for a known q(t) would
//    need a continuous input; a held constant Q keeps the problem smooth, and a long period of
//    0.2 s means few re-initialisations, so that the reference is good to ~1e-12).
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/integrators/arkode.hpp>
#include <sgfpt/integrators/convergence_order.hpp>
#include <sgfpt/integrators/cvode.hpp>
#include <sgfpt/integrators/euler.hpp>
#include <sgfpt/integrators/rk4.hpp>
#include <sgfpt/integrators/semi_implicit_euler.hpp>
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/integrator_params.hpp>
#include <sgfpt/integrator_registry.hpp>
#include <sgfpt/types.hpp>

namespace {

using namespace sgfpt;

// ---- the integrator kinds ----

template <class Method>
struct FixedKind {
  static constexpr bool fixed = true;
  static IntegratorConfig config(double h) {
    return IntegratorConfig::of(Method::name, FixedStepParams{h});
  }
  static int order() { return Method::order; }
};
using EulerKind = FixedKind<Euler>;
using SemiImplicitEulerKind = FixedKind<SemiImplicitEuler>;
using Rk4Kind = FixedKind<Rk4>;

template <CvodeParams::Method M>
struct CvodeKind {
  static constexpr bool fixed = false;
  static IntegratorConfig config(double rtol) {
    CvodeParams p;
    p.method = M;
    p.rtol = rtol;
    p.atol = rtol * 1e-2;
    p.max_steps = 100000;
    return IntegratorConfig::of("cvode", p);
  }
};

// The table names as types (a string cannot be a template argument portably).
#define SGFPT_TABLE(Name, id) struct Name { static constexpr const char* name = "ARKODE_" id; };
SGFPT_TABLE(HeunEuler, "HEUN_EULER_2_1_2")
SGFPT_TABLE(BogackiShampine, "BOGACKI_SHAMPINE_4_2_3")
SGFPT_TABLE(KnothWolke, "KNOTH_WOLKE_3_3")
SGFPT_TABLE(Zonneveld, "ZONNEVELD_5_3_4")
SGFPT_TABLE(SayfyAburub, "SAYFY_ABURUB_6_3_4")  // run on ARKStep (ERKStep 6.4 mishandles it)
SGFPT_TABLE(DormandPrince, "DORMAND_PRINCE_7_4_5")
SGFPT_TABLE(Verner, "VERNER_8_5_6")
#undef SGFPT_TABLE

template <class Table, bool Fixed>
struct ArkodeKind {
  static constexpr bool fixed = Fixed;
  static IntegratorConfig config(double setting) {
    ArkodeParams p;
    p.table = Table::name;
    p.fixed_step = Fixed;
    p.step = setting;
    p.rtol = setting;
    p.atol = setting * 1e-2;
    p.max_steps = 100000;
    return IntegratorConfig::of("arkode", p);
  }
  static int order() { return erk_table_info(Table::name).order; }
};

// ---- problem 1: the harmonic oscillator through the generic interfaces ----

constexpr double kOscillatorEnd = 2.0;

struct OscillatorOde final : OdeSystem {
  int dimension() const override { return 2; }
  bool rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    return true;
  }
};

double oscillator_error(const double* y) {
  return std::max(std::fabs(y[0] - std::cos(kOscillatorEnd)),
                  std::fabs(y[1] + std::sin(kOscillatorEnd)));
}

template <class Stepper>
double fixed_template_error(double h) {
  auto f = [](const Vec2& x) { return Vec2(x[1], -x[0]); };
  Vec2 x(1.0, 0.0);
  for (long i = 0, n = std::lround(kOscillatorEnd / h); i < n; ++i) Stepper::step(f, x, h);
  return oscillator_error(x.data());
}

template <class Kind>
double oscillator_run(double setting) {
  const IntegratorConfig c = Kind::config(setting);
  if (c.kind == Euler::name) return fixed_template_error<Euler>(setting);
  if (c.kind == SemiImplicitEuler::name) return fixed_template_error<SemiImplicitEuler>(setting);
  if (c.kind == Rk4::name) return fixed_template_error<Rk4>(setting);
  OscillatorOde ode;
  double y[2] = {1.0, 0.0};
  const auto integrator = find_integrator(c.kind)->make(c.params, ode);
  const IntegrationStatus status = integrator->advance(0.0, kOscillatorEnd, y);
  EXPECT_TRUE(status.ok()) << status.message;
  return oscillator_error(y);
}

// ---- problem 2: the pendulum in open loop under a constant Q ----

constexpr double kPeriod = 0.2;

ExperimentConfig pendulum_experiment() {
  return io::parse_descriptor(nlohmann::json::parse(R"({
    "name": "constant_Q", "duration": 2.0,
    "trajectory": {"q1": {"offset": 0.9, "terms": []}, "q2": {"offset": 0.0, "terms": []}},
    "initial_state": {"q": [0.95, -0.05], "qdot": [0.8, 1.0]},
    "controller": {"period": 0.2, "model": {"kind": "affine"}},
    "integrator": {"kind": "euler", "step": 0.2}})"));
}

const std::vector<Eigen::VectorXd>& constant_inputs() {
  static const std::vector<Eigen::VectorXd> Q(10, Eigen::VectorXd(Vec2(5.5, 0.2)));  // q1 swings about asin(5.5/(m g L))
  return Q;
}

const accuracy::Trajectory& pendulum_reference() {
  static const accuracy::Trajectory ref = [] {
    IntegratorConfig c = CvodeKind<CvodeParams::Method::adams>::config(1e-13);
    c.as<CvodeParams>().atol = 1e-15;
    return accuracy::simulate(pendulum_experiment(), c, &constant_inputs());
  }();
  return ref;
}

template <class Kind>
double pendulum_run(double setting) {
  const accuracy::Trajectory t = accuracy::simulate(pendulum_experiment(), Kind::config(setting), &constant_inputs());
  EXPECT_TRUE(t.ok()) << t.summary.message;
  const auto e = accuracy::compare(t, pendulum_reference());
  return e ? e->max : NAN;
}

// ---- the checks ----

// Coarsest step per order: errors stay well above round-off and the reference's error, and
// in the asymptotic regime. Pendulum steps divide the period (0.2 / n).
double oscillator_coarsest(int order) {
  constexpr double h[] = {0, 2e-3, 2e-2, 5e-2, 1e-1, 2e-1, 2.5e-1};
  return h[order];
}
double pendulum_coarsest(int order) {
  constexpr double n[] = {0, 200, 20, 10, 5, 2, 1};
  return kPeriod / n[order];
}

template <class Kind>
void expect_order(double (*run)(double), double coarsest, const char* problem) {
  std::vector<double> steps, errors;
  for (double h = coarsest; steps.size() < 4; h /= 2) {
    steps.push_back(h);
    errors.push_back(run(h));
  }
  const double slope = log_log_slope(steps, errors).value_or(NAN);
  std::printf("%s order %d: %.3g %.3g %.3g %.3g slope %.3f\n", problem, Kind::order(), errors[0], errors[1], errors[2], errors[3], slope);
  EXPECT_NEAR(slope, Kind::order(), 0.3)
      << problem << ": errors " << errors[0] << " … " << errors[3] << " for steps " << steps[0]
      << " … " << steps[3];
}

template <class Kind>
void expect_tolerance(double (*run)(double), double factor, const char* problem) {
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    const double error = run(rtol);
    std::printf("%s rtol %g: %.3g (%.3g x)\n", problem, rtol, error, error / rtol);
    EXPECT_LE(error, factor * rtol) << problem << " at rtol " << rtol;
  }
}

template <class Kind>
class EveryIntegrator : public ::testing::Test {};

using Kinds = ::testing::Types<
    EulerKind, SemiImplicitEulerKind, Rk4Kind, CvodeKind<CvodeParams::Method::adams>,
    CvodeKind<CvodeParams::Method::bdf>, ArkodeKind<HeunEuler, true>, ArkodeKind<BogackiShampine, true>,
    ArkodeKind<KnothWolke, true>, ArkodeKind<Zonneveld, true>, ArkodeKind<SayfyAburub, true>,
    ArkodeKind<DormandPrince, true>, ArkodeKind<Verner, true>, ArkodeKind<DormandPrince, false>,
    ArkodeKind<BogackiShampine, false>>;
TYPED_TEST_SUITE(EveryIntegrator, Kinds);

TYPED_TEST(EveryIntegrator, HarmonicOscillator) {
  if constexpr (TypeParam::fixed)
    expect_order<TypeParam>(&oscillator_run<TypeParam>, oscillator_coarsest(TypeParam::order()),
                            "oscillator");
  else  // global error over 2 time units: within a small multiple of the tolerance
    expect_tolerance<TypeParam>(&oscillator_run<TypeParam>, 100.0, "oscillator");
}

TYPED_TEST(EveryIntegrator, OpenLoopPendulumUnderConstantQ) {
  ASSERT_TRUE(pendulum_reference().ok());
  if constexpr (TypeParam::fixed)
    expect_order<TypeParam>(&pendulum_run<TypeParam>, pendulum_coarsest(TypeParam::order()),
                            "pendulum");
  else  // 10 re-initialisations (one per period): the local errors add up
    expect_tolerance<TypeParam>(&pendulum_run<TypeParam>, 100.0, "pendulum");
}

}  // namespace
