// Realistic, varying inputs for the micro-benchmarks: the states and signals of a recorded
// paper run, cycled through so that no two consecutive iterations see the same input.
#pragma once

#include <string>
#include <vector>

#include <sgfpt/config.hpp>
#include <sgfpt/law/fpt_row.hpp>
#include <sgfpt/simulation.hpp>

namespace sgfpt::bench {

ExperimentConfig paper_config(const std::string& name);  // experiments/paper/<name>.json

struct RecordedInputs {
  std::vector<FptRow<2>> rows;  // 1024 consecutive control cycles
  const FptRow<2>& operator[](size_t i) const { return rows[i & 1023]; }
};

const RecordedInputs& recorded_inputs();  // from fully_soft_adaptive, t ∈ [1, 2.024) s

}  // namespace sgfpt::bench
