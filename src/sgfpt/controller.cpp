#include "sgfpt/controller.hpp"

#include <stdexcept>

#include "sgfpt/sigmoid/fixed_point.hpp"

namespace sgfpt {
namespace {

double fixed_point_of(const AdaptationConfig& a) {
  if (a.fixed_point && a.fixed_point->sigmoid == a.sigmoid) return a.fixed_point->x;
  const auto p = contractive_fixed_point(Sigmoid(a.sigmoid));
  if (!p) throw std::invalid_argument("the sigmoid has no contractive fixed point");
  return p->x;
}

Controller::Deformation deformation_of(const AdaptationConfig& a) {
  switch (a.kind) {
    case AdaptationKind::none: break;
    case AdaptationKind::sgfpt: return SgfptDeformation(a, fixed_point_of(a));
    case AdaptationKind::rfpt: return RfptDeformation(a);
  }
  return std::monostate{};
}

}  // namespace

Controller::Controller(const ExperimentConfig& c)
    : kinematics_(c.lambda, c.controller.period),
      deformation_(deformation_of(c.controller.adaptation)),
      tuner_(c.controller.adaptation.tuner, c.controller.adaptation.scaling),
      model_(c.controller.model, c.plant) {}

}  // namespace sgfpt
