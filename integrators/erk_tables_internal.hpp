// Loading ERK tables as SUNDIALS objects (for arkode.cpp and erk_tables.cpp).
#pragma once

#include <string>

#include "integrators/erk_tables.hpp"
#include "integrators/sundials_support.hpp"

namespace sgfpt::sundials {

// Throws std::invalid_argument for an unknown name.
ButcherTable load_erk_table(const std::string& name);
ErkTableInfo table_info(const std::string& name, ARKodeButcherTable table);

}  // namespace sgfpt::sundials
