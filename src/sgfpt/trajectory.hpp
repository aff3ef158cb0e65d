// Nominal trajectory qN(t) = offset + Σ a sin(ω t + φ) with analytic derivatives (SPEC 2).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "sgfpt/config.hpp"
#include "sgfpt/plant/pendulum.hpp"

namespace sgfpt {

struct NominalSample {
  Vec2 q, dq, ddq;
};

class NominalTrajectory {
 public:
  explicit NominalTrajectory(const std::array<NominalCoordinate, 2>& coords) : c_(coords) {}

  NominalSample at(double t) const {
    NominalSample s;
    for (int j = 0; j < 2; ++j) {
      double q = c_[j].offset, dq = 0.0, ddq = 0.0;
      for (const HarmonicTerm& h : c_[j].terms) {
        const double arg = h.omega * t + h.phase;
        const double sn = std::sin(arg), cs = std::cos(arg);
        q += h.amplitude * sn;
        dq += h.amplitude * h.omega * cs;
        ddq -= h.amplitude * (h.omega * h.omega) * sn;
      }
      s.q[j] = q; s.dq[j] = dq; s.ddq[j] = ddq;
    }
    return s;
  }

 private:
  std::array<NominalCoordinate, 2> c_;
};

}  // namespace sgfpt
