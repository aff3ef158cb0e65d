/// @file
/// The pendulum's approximate models (docs/model.md §5): exact, analytic, and the paper's
/// affine (III.A), soft (III.B) and fully soft (III.C) models with fuzzy μs ≈ sin, μc ≈ cos.
#pragma once

#include <cmath>

#include <sgfpt/config.hpp>
#include <sgfpt/fuzzy/fuzzy_approximator.hpp>
#include <sgfpt/model/model.hpp>
#include <sgfpt/plant/pendulum.hpp>

namespace sgfpt {

/// The pendulum's model family (Pendulum::Model): exact, analytic, affine, soft and fully soft, chosen by `model.kind` (docs/model.md §5).
class PendulumModel final : public Model<2> {
 public:
  /// The model c describes; `exact` takes the plant's own parameters, the others c's m, L, g, ĥ and fuzzy approximators.
  PendulumModel(const ModelConfig& c, const PlantParams& plant)
      : kind_(c.kind),
        m_(c.kind == ModelKind::exact ? plant.m : c.m),
        L_(c.kind == ModelKind::exact ? plant.L : c.L),
        g_(c.kind == ModelKind::exact ? plant.g : c.g),
        h_const_(c.h_const[0], c.h_const[1]),
        mus_(c.fuzzy_sin, [](double x) { return std::sin(x); }),
        muc_(c.fuzzy_cos, [](double x) { return std::cos(x); }) {}

  /// Every ModelKind is one of this family's.
  static bool accepts(ModelKind) { return true; }

  /// The torque that realises the (deformed) acceleration r according to the model.
  Vec2 torque(const Vec2& q, const Vec2& dq, const Vec2& r) const override {
    const double mL2 = m_ * (L_ * L_);
    switch (kind_) {
      case ModelKind::exact:
      case ModelKind::analytic: {
        const double s = std::sin(q[0]), c = std::cos(q[0]);
        return inertia(mL2, s, r) + pendulum_h(m_, L_, g_, s, c, dq[0], dq[1]);
      }
      case ModelKind::affine:  // paper III.A
        return inertia(mL2, std::sin(q[0]), r) + h_const_;
      case ModelKind::soft:  // paper III.B: μs in the inertia matrix only
        return inertia(mL2, mus_(q[0]), r) + h_const_;
      case ModelKind::fully_soft: {  // paper III.C: μs, μc in every term
        const double s = mus_(q[0]), c = muc_(q[0]);
        return inertia(mL2, s, r) + pendulum_h(m_, L_, g_, s, c, dq[0], dq[1]);
      }
    }
    return Vec2::Constant(std::nan(""));
  }

  /// Ĥ(q) = diag(m L², m L² s²), s = sin q1, or μs(q1) for the soft models.
  Mat<2> H(const Vec2& q) const override {
    const double mL2 = m_ * (L_ * L_);
    const double s = kind_ == ModelKind::soft || kind_ == ModelKind::fully_soft ? mus_(q[0])
                                                                                : std::sin(q[0]);
    Mat<2> m = Mat<2>::Zero();
    m(0, 0) = mL2;
    m(1, 1) = mL2 * (s * s);
    return m;
  }
  /// ĥ(q, dq): the torque for r = 0.
  Vec2 h(const Vec2& q, const Vec2& dq) const override {
    return torque(q, dq, Vec2::Zero());  // ĥ = Ĥ·0 + ĥ
  }
  int theta_size() const override { return Pendulum::theta_size; }  ///< 2: θ = (m L², m g L)
  /// θ of the model's m, L, g (every kind: only the parameters matter, docs/model.md §15.1).
  std::vector<double> theta() const override { return Pendulum::theta({m_, L_, g_}); }
  /// The pendulum's Y with the true sin, cos (the plant's structure).
  void regressor(const Vec2& q, const Vec2& dq, const Vec2& dq_r, const Vec2& ddq_r,
                 Regressor& Y) const override {
    plant_regressor<Pendulum>(q, dq, dq_r, ddq_r, Y);
  }

 private:
  static Vec2 inertia(double mL2, double s, const Vec2& r) {  // Ĥ r, Ĥ = diag(mL², mL² s²)
    return Vec2(mL2 * r[0], mL2 * (s * s) * r[1]);
  }

  ModelKind kind_;
  double m_, L_, g_;
  Vec2 h_const_;
  FuzzyApproximator mus_, muc_;
};

}  // namespace sgfpt
