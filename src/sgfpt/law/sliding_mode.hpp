/// @file
/// The law `sliding_mode` (docs/model.md §15.2): computed torque on the approximate model with
/// a saturated switching term in a boundary layer of width φ around s = 0.
#pragma once

#include <algorithm>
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

/// The keys of `sliding_mode` (keys of `controller`).
struct SlidingModeParams {
  double lambda = 20.0;  ///< Λ of eq. 15.1 [1/s]
  std::vector<double> K;  ///< switching gains, one per joint (default 10 each)
  double phi = 0.05;  ///< boundary layer width φ

  /// K = 10 for each of the plant's joints.
  static SlidingModeParams defaults(const LawContext& c) {
    SlidingModeParams p;
    p.K.assign(static_cast<std::size_t>(c.joints), 10.0);
    return p;
  }
  /// lambda > 0, K ≥ 0 (n numbers), phi > 0.
  void fields(FieldVisitor& v) {
    v.number("lambda", lambda, positive);
    v.numbers("K", K, non_negative);
    v.number("phi", phi, positive);
  }
  bool operator==(const SlidingModeParams&) const = default;  ///< memberwise
};

/// Sliding mode with a boundary layer over N joints (eqs. 15.4–15.5).
template <int N>
class SlidingModeLaw final : public Law<N> {
 public:
  static constexpr std::string_view name = "sliding_mode";  ///< the descriptor's `controller.law`
  using Params = SlidingModeParams;  ///< lambda, K, phi

  /// The law of the Config's law parameters over the approximate model m; throws
  /// std::invalid_argument when they are not sliding_mode's or K has not N entries.
  SlidingModeLaw(const ExperimentConfig& c, std::unique_ptr<Model<N>> m)
      : p_(law_params_of<Params>(c)), model_(std::move(m)) {
    if (p_.K.size() != static_cast<std::size_t>(N))
      throw std::invalid_argument("sliding_mode: K needs " + std::to_string(N) + " entries");
  }

  /// ddq{j}_ref, s{j} before the plant's columns; nothing after.
  LawColumns columns() const override {
    LawColumns c;
    for (const char* g : {"ddq{}_ref", "s{}"})
      for (std::string& s : joint_columns(g, N)) c.before.push_back(std::move(s));
    return c;
  }

  /// Q_k = Ĥ (ddq_r − K ∘ sat(s/φ)) + ĥ (eqs. 15.4–15.5).
  LawStatus step(long, const NominalSample<N>& nominal, const Vec<N>& q, const Vec<N>& dq,
                 const Vec<N>&, Vec<N>& Q, double* before, double*) override {
    const ReferenceMotion<N> r = ReferenceMotion<N>::of(nominal, q, dq, p_.lambda);
    Vec<N> cmd;
    for (int j = 0; j < N; ++j) {
      const double sat = std::min(1.0, std::max(-1.0, r.s[j] / p_.phi));  // (15.4)
      cmd[j] = r.ddq_r[j] - p_.K[static_cast<std::size_t>(j)] * sat;
    }
    Q = model_->torque(q, dq, cmd);  // (15.5)
    if (before != nullptr) {
      for (int j = 0; j < N; ++j) {
        before[j] = r.ddq_r[j];
        before[N + j] = r.s[j];
      }
    }
    return cmd.allFinite() && r.s.allFinite() ? LawStatus::ok : LawStatus::not_finite;
  }

 private:
  Params p_;
  std::unique_ptr<Model<N>> model_;
};

}  // namespace sgfpt
