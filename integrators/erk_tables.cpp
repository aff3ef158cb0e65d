#include <sgfpt/integrators/erk_tables.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <sgfpt/integrators/erk_tables_internal.hpp>

namespace sgfpt {
namespace {

// ARKODE_ERKTableID of SUNDIALS 6.4, in enum order (arkode/arkode_butcher_erk.h). 6.4 has no
// id-to-name function, so the list is written here and checked against the enum's size.
const std::vector<std::string> kErkTableNames = {
    "ARKODE_HEUN_EULER_2_1_2",      "ARKODE_BOGACKI_SHAMPINE_4_2_3",
    "ARKODE_ARK324L2SA_ERK_4_2_3",  "ARKODE_ZONNEVELD_5_3_4",
    "ARKODE_ARK436L2SA_ERK_6_3_4",  "ARKODE_SAYFY_ABURUB_6_3_4",
    "ARKODE_CASH_KARP_6_4_5",       "ARKODE_FEHLBERG_6_4_5",
    "ARKODE_DORMAND_PRINCE_7_4_5",  "ARKODE_ARK548L2SA_ERK_8_4_5",
    "ARKODE_VERNER_8_5_6",          "ARKODE_FEHLBERG_13_7_8",
    "ARKODE_KNOTH_WOLKE_3_3",       "ARKODE_ARK437L2SA_ERK_7_3_4",
    "ARKODE_ARK548L2SAb_ERK_8_4_5",
};
static_assert(ARKODE_MAX_ERK_NUM - ARKODE_MIN_ERK_NUM + 1 == 15,
              "the installed SUNDIALS has a different set of ERK tables: update kErkTableNames");

}  // namespace

const std::vector<std::string>& erk_table_names() { return kErkTableNames; }

bool is_erk_table_name(const std::string& name) {
  return std::find(kErkTableNames.begin(), kErkTableNames.end(), name) != kErkTableNames.end();
}

ErkTableInfo erk_table_info(const std::string& name) {
  return integrators::detail::table_info(name, integrators::detail::load_erk_table(name).get());
}

namespace integrators::detail {

ButcherTable load_erk_table(const std::string& name) {
  if (!is_erk_table_name(name)) {
    std::ostringstream msg;
    msg << "arkode: unknown explicit Butcher table \"" << name << "\"; known tables:";
    for (const auto& n : kErkTableNames) msg << ' ' << n;
    throw std::invalid_argument(msg.str());
  }
  return ButcherTable(check_created(ARKodeButcherTable_LoadERKByName(name.c_str()),
                                    "ARKodeButcherTable_LoadERKByName"));
}

ErkTableInfo table_info(const std::string& name, ARKodeButcherTable b) {
  const int s = b->stages;
  bool last_stage_is_solution = true;
  for (int j = 0; j < s; ++j) last_stage_is_solution &= b->A[s - 1][j] == b->b[j];
  const bool mishandled = b->c[s - 1] == 1.0 && !last_stage_is_solution;
  return ErkTableInfo{name, s, b->q, b->d != nullptr ? b->p : 0, mishandled};
}

}  // namespace integrators::detail
}  // namespace sgfpt
