// The adaptive controller of one control cycle (SPEC 3–6): kinematic block, adaptive
// deformation, tuner and approximate model. Holds the controller's memory (r_{k−1}, eint, α).
#pragma once

#include <variant>

#include "sgfpt/adaptation/forgetting_buffer.hpp"
#include "sgfpt/adaptation/rfpt.hpp"
#include "sgfpt/adaptation/sgfpt.hpp"
#include "sgfpt/config.hpp"
#include "sgfpt/kinematics.hpp"
#include "sgfpt/model/approximate_model.hpp"
#include "sgfpt/trajectory.hpp"

namespace sgfpt {

struct ControlOutput {
  Vec2 desired;   // ddqDes_k
  Vec2 deformed;  // r_k (ddqDef)
  Vec2 Q;         // torque held over [t_k, t_{k+1})
  Vec2 alpha;     // the α used in this cycle
  Vec2 buffer;    // the forgetting buffer after this cycle's update
  bool in_domain = true;  // false: the sigmoid was evaluated outside its domain
};

class Controller {
 public:
  // SGFPT: x* is the one the Config carries when it was computed for this sigmoid (the
  // descriptor parser fills it in), else it is computed here; throws std::invalid_argument
  // when the sigmoid has no contractive fixed point (the descriptor layer rejects such
  // configurations before this point).
  Controller(const ExperimentConfig& c);

  // Cycle k at t_k with the measured state and the response f_{k−1} observed for r_{k−1}.
  ControlOutput step(long k, const NominalSample& nominal, const Vec2& q, const Vec2& dq,
                     const Vec2& f_prev) {
    ControlOutput out;
    out.desired = kinematics_.desired_acceleration(nominal, q, dq);
    out.alpha = tuner_.alpha();
    if (k == 0 || std::holds_alternative<std::monostate>(deformation_)) {  // none, or cycle 0
      out.deformed = out.desired;
    } else if (const auto* sgfpt = std::get_if<SgfptDeformation>(&deformation_)) {
      out.deformed = sgfpt->deformed_acceleration(r_prev_, f_prev, out.desired, out.alpha,
                                                  out.in_domain);
    } else {
      out.deformed = std::get_if<RfptDeformation>(&deformation_)
                         ->deformed_acceleration(r_prev_, f_prev, out.desired);
    }
    tuner_.update(k, out.deformed, r_prev_);
    out.buffer = tuner_.buffer();
    out.Q = model_.torque(q, dq, out.deformed);
    r_prev_ = out.deformed;
    return out;
  }

  // The adaptive deformation of the configured kind only (none: std::monostate).
  using Deformation = std::variant<std::monostate, SgfptDeformation, RfptDeformation>;

 private:
  KinematicBlock kinematics_;
  Deformation deformation_;
  ForgettingBufferTuner tuner_;
  ApproximateModel model_;
  Vec2 r_prev_ = Vec2::Zero();
};

}  // namespace sgfpt
