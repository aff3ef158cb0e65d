// The plants and laws sgfpt ships: one line each (docs/extending.md).
#include <sgfpt/controller.hpp>
#include <sgfpt/model/approximate_model.hpp>
#include <sgfpt/plant/pendulum.hpp>
#include <sgfpt/registry.hpp>
#include <sgfpt/simulation_impl.hpp>

namespace sgfpt {

void register_builtins() {
  register_plant<Pendulum>();
  register_law<FptAnyModel>();
}

}  // namespace sgfpt
