// The fuzzy approximators of a model descriptor (SPEC 5.1, 9): each of /controller/model/fuzzy/
// {sin, cos} is either a built-in partition {membership, rules, range, sigma} or a fuzzy system
// read from a file {"file": "path.fll" | "path.fis"}, the path relative to `base` (the
// descriptor's directory; empty: the current directory). Internal to src/experiment.
#pragma once

#include <filesystem>

#include "experiment/descriptor_reader.hpp"
#include "sgfpt/config.hpp"

namespace sgfpt::experiment::detail {

void read_fuzzy_slot(const Object& o, FuzzyPartition& p, const std::filesystem::path& base);

}  // namespace sgfpt::experiment::detail
