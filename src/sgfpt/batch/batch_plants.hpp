/// @file
/// The plants the batch engine compiles (docs/batch.md): one line each in BatchPlants. A plant
/// there must declare `template <class S> using ParamsOf` (its Params over a SIMD batch, only
/// S members in the order of Params's doubles) and be templated on S in its dynamics.
#pragma once

#include <cstddef>
#include <string_view>
#include <tuple>
#include <utility>

#include <sgfpt/plant/duffing.hpp>
#include <sgfpt/plant/pendulum.hpp>
#include <sgfpt/plant/two_link_arm.hpp>
#include <sgfpt/plant/van_der_pol.hpp>

namespace sgfpt::batch {

/// The batch engine's plants; Target::run's plant index is the position here.
using BatchPlants = std::tuple<Pendulum, TwoLinkArm, Duffing, VanDerPol>;

/// f.template operator()<P>() for P the index-th of BatchPlants; nothing for another index.
template <class F>
void with_plant(int index, F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((index == static_cast<int>(I) ? (f.template operator()<std::tuple_element_t<I, BatchPlants>>(), 0) : 0), ...);
  }(std::make_index_sequence<std::tuple_size_v<BatchPlants>>{});
}

}  // namespace sgfpt::batch
