// One SIMD target's batch loops (batch.hpp's Target): compiled once per target by
// src/sgfpt/batch/CMakeLists.txt with that target's flags, SGFPT_BATCH_ARCH (the xsimd
// architecture) and SGFPT_BATCH_TARGET (the Target's name). Everything here is a template over
// the architecture, so no function it emits is one a baseline caller could be linked to
// (test batch.no_shared_code checks the object files).
#include <sgfpt/batch/batch_simulation.hpp>  // first: it declares the batch's scalar:: functions
#include <sgfpt/batch/batch_plants.hpp>

namespace sgfpt::batch {
namespace {

using A = SGFPT_BATCH_ARCH;

void run(int plant, void* book, const std::atomic<bool>* stop, double* x) {
  with_plant(plant, [&]<class P>() {
    BatchSimulationOf<P, A> sim(*static_cast<LaneBook<P::dofs>*>(book));
    sim.run(stop);
    sim.state(x);
  });
}

}  // namespace

extern const Target SGFPT_BATCH_TARGET;
const Target SGFPT_BATCH_TARGET{A::name(), Batch<A>::size, run};

}  // namespace sgfpt::batch
