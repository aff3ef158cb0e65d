#include <stdexcept>

#include <sgfpt/controller.hpp>
#include <sgfpt/sigmoid/fixed_point.hpp>

namespace sgfpt {

double fixed_point_of(const AdaptationConfig& a) {
  if (a.fixed_point && a.fixed_point->sigmoid == a.sigmoid) return a.fixed_point->x;
  const auto p = contractive_fixed_point(Sigmoid(a.sigmoid));
  if (!p) throw std::invalid_argument("the sigmoid has no contractive fixed point");
  return p->x;
}

Controller::Controller(const ExperimentConfig& c)
    : FptLaw<2, PendulumModel>(c, PendulumModel(c.controller.model, c.plant.as<PlantParams>())) {}

}  // namespace sgfpt
