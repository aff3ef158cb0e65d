#include "sgfpt/controller.hpp"

#include <stdexcept>

#include "sgfpt/sigmoid/fixed_point.hpp"

namespace sgfpt {
namespace {

double fixed_point_of(const AdaptationConfig& a) {
  if (a.kind != AdaptationKind::sgfpt) return 0.0;  // x* only enters the SGFPT deformation
  const auto p = contractive_fixed_point(Sigmoid(a.sigmoid));
  if (!p) throw std::invalid_argument("the sigmoid has no contractive fixed point");
  return p->x;
}

}  // namespace

Controller::Controller(const ExperimentConfig& c)
    : kind_(c.controller.adaptation.kind),
      kinematics_(c.lambda, c.controller.period),
      sgfpt_(c.controller.adaptation, fixed_point_of(c.controller.adaptation)),
      rfpt_(c.controller.adaptation),
      tuner_(c.controller.adaptation.tuner, c.controller.adaptation.scaling),
      model_(c.controller.model, c.plant) {}

}  // namespace sgfpt
