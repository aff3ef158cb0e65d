#include "bench_inputs.hpp"

#include <sgfpt/io/descriptor.hpp>

namespace sgfpt::bench {

ExperimentConfig paper_config(const std::string& name) {
  return io::load_descriptor(std::string(SGFPT_SOURCE_DIR) + "/experiments/paper/" + name + ".json");
}

namespace {
struct Recorder final : RowSink {
  std::vector<FptRow<2>>* out;
  void row(const Row& r) override {
    if (r.k >= 1000 && out->size() < 1024) out->push_back(FptRow<2>::of(r));
  }
};
}  // namespace

const RecordedInputs& recorded_inputs() {
  static const RecordedInputs inputs = [] {
    RecordedInputs in;
    Simulation sim(paper_config("fully_soft_adaptive"));
    Recorder rec;
    rec.out = &in.rows;
    sim.run(&rec);
    return in;
  }();
  return inputs;
}

}  // namespace sgfpt::bench
