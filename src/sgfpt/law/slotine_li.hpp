/// @file
/// The law `slotine_li` (docs/model.md §15.1): Slotine and Li's adaptive computed torque,
/// Q = Y θ̂ − KD ∘ s with the gradient update of θ̂ at the control rate.
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sgfpt/law/law.hpp>
#include <sgfpt/law/reference_motion.hpp>
#include <sgfpt/params.hpp>

namespace sgfpt {

/// The keys of `slotine_li` (keys of `controller`).
struct SlotineLiParams {
  double lambda = 20.0;  ///< Λ of eq. 15.1 [1/s]
  std::vector<double> KD;  ///< damping gains, one per joint (default 100 each)
  std::vector<double> gamma;  ///< adaptation gains Γ, one per entry of θ (required)
  std::vector<double> theta0;  ///< θ̂(0), one per entry of θ (default: θ of the approximate model)
  bool regressor = true;  ///< the plant declares a regressor (not a key: from the context)

  /// KD = 100 per joint, θ̂(0) = θ of the model; gamma sized p (the descriptor must give it).
  static SlotineLiParams defaults(const LawContext& c) {
    SlotineLiParams p;
    p.KD.assign(static_cast<std::size_t>(c.joints), 100.0);
    p.gamma.assign(c.theta.size(), 0.0);
    p.theta0 = c.theta;
    p.regressor = !c.theta.empty();
    return p;
  }
  /// lambda > 0, KD ≥ 0 (n numbers), gamma > 0 and theta0 (p numbers each).
  void fields(FieldVisitor& v) {
    v.number("lambda", lambda, positive);
    v.numbers("KD", KD, non_negative);
    if (!regressor) {
      v.invalid("law", "control law 'slotine_li' needs a plant that declares a regressor Y "
                       "(theta_size and regressor, docs/extending.md)");
      return;
    }
    v.required_numbers("gamma", gamma, positive);
    v.numbers("theta0", theta0);
  }
  bool operator==(const SlotineLiParams&) const = default;  ///< memberwise
};

/// Slotine–Li adaptive control over N joints (eqs. 15.2–15.3).
template <int N>
class SlotineLiLaw final : public Law<N> {
 public:
  static constexpr std::string_view name = "slotine_li";  ///< the descriptor's `controller.law`
  using Params = SlotineLiParams;  ///< lambda, KD, gamma, theta0

  /// The law of the Config's law parameters with the regressor of model m's plant; throws
  /// std::invalid_argument when they are not slotine_li's, the plant has none or the sizes do
  /// not match it.
  SlotineLiLaw(const ExperimentConfig& c, std::unique_ptr<Model<N>> m)
      : p_(law_params_of<Params>(c)), model_(std::move(m)),
        T_(c.controller.period) {
    const auto p = static_cast<std::size_t>(model_->theta_size());
    if (p == 0) throw std::invalid_argument("slotine_li needs a plant with a regressor");
    if (p_.gamma.size() != p || p_.theta0.size() != p || p_.KD.size() != N)
      throw std::invalid_argument("slotine_li: gamma and theta0 need " + std::to_string(p) +
                                  " entries, KD " + std::to_string(N));
    theta_ = Eigen::VectorXd::Map(p_.theta0.data(), static_cast<Eigen::Index>(p));
    Y_.resize(N, static_cast<Eigen::Index>(p));
  }

  /// ddq{j}_ref, s{j} before the plant's columns; theta1 … thetap after Q.
  LawColumns columns() const override {
    LawColumns c;
    for (const char* g : {"ddq{}_ref", "s{}"})
      for (std::string& s : joint_columns(g, N)) c.before.push_back(std::move(s));
    c.after = joint_columns("theta{}", static_cast<int>(p_.theta0.size()));
    return c;
  }

  /// Q_k = Y θ̂_k − KD ∘ s (15.2); then θ̂_{k+1} = θ̂_k − (T Γ) ∘ (Yᵀ s) (15.3).
  LawStatus step(long, const NominalSample<N>& nominal, const Vec<N>& q, const Vec<N>& dq,
                 const Vec<N>&, Vec<N>& Q, double* before, double* after) override {
    const ReferenceMotion<N> r = ReferenceMotion<N>::of(nominal, q, dq, p_.lambda);
    model_->regressor(q, dq, r.dq_r, r.ddq_r, Y_);
    const Eigen::Index p = Y_.cols();
    // Sums in index order, written out, so that the bits do not depend on Eigen's kernels.
    for (int i = 0; i < N; ++i) {
      double y_theta = 0.0;
      for (Eigen::Index j = 0; j < p; ++j) y_theta += Y_(i, j) * theta_[j];
      Q[i] = y_theta - p_.KD[static_cast<std::size_t>(i)] * r.s[i];  // (15.2)
    }
    if (before != nullptr) {
      for (int j = 0; j < N; ++j) {
        before[j] = r.ddq_r[j];
        before[N + j] = r.s[j];
      }
      for (Eigen::Index j = 0; j < p; ++j) after[j] = theta_[j];  // θ̂_k, used in cycle k
    }
    bool finite = r.s.allFinite() && r.ddq_r.allFinite();
    for (Eigen::Index j = 0; j < p; ++j) {
      double yts = 0.0;
      for (int i = 0; i < N; ++i) yts += Y_(i, j) * r.s[i];
      theta_[j] = theta_[j] - (T_ * p_.gamma[static_cast<std::size_t>(j)]) * yts;  // (15.3)
      finite = finite && std::isfinite(theta_[j]);
    }
    return finite ? LawStatus::ok : LawStatus::not_finite;
  }

 private:
  Params p_;
  std::unique_ptr<Model<N>> model_;
  double T_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTheta, 1> theta_;
  typename Model<N>::Regressor Y_;
};

}  // namespace sgfpt
