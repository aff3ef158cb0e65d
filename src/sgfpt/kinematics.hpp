// The kinematic block: PID-type desired acceleration (paper eq. 10, SPEC 3).
#pragma once

#include "sgfpt/plant/pendulum.hpp"
#include "sgfpt/trajectory.hpp"

namespace sgfpt {

class KinematicBlock {
 public:
  KinematicBlock(double lambda, double period) : lambda_(lambda), T_(period) {}

  // ddqDes_k from the nominal sample at t_k and the measured q, dq. Updates eint (eq. 10b,
  // rectangle rule including the current sample).
  Vec2 desired_acceleration(const NominalSample& n, const Vec2& q, const Vec2& dq) {
    const Vec2 e = n.q - q;                                       // eq. 10a
    const Vec2 de = n.dq - dq;
    eint_ += T_ * e;                                              // eq. 10b
    const double L = lambda_, L3 = L * L * L, L2x3 = 3.0 * L * L, Lx3 = 3.0 * L;
    return n.ddq + L3 * eint_ + L2x3 * e + Lx3 * de;              // eq. 10d
  }

 private:
  double lambda_, T_;
  Vec2 eint_ = Vec2::Zero();
};

}  // namespace sgfpt
