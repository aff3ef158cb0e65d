#include <sgfpt/integrator_params.hpp>

#include <sgfpt/integrator_kinds.hpp>

#include <sgfpt/integrators/erk_tables.hpp>
#include <sgfpt/spelling.hpp>

namespace sgfpt {

void CvodeParams::fields(FieldVisitor& v) {
  std::size_t m = static_cast<std::size_t>(method);
  v.choice("method", m, kCvodeMethodNames, "CVODE method");
  method = static_cast<Method>(m);
  v.number("rtol", rtol, positive);
  v.number("atol", atol, positive);
  v.integer("max_steps", max_steps, at_least(1.0));  // SUNDIALS' mxstep is a long
}

CvodeIntegrator::Settings CvodeParams::settings() const {
  CvodeIntegrator::Settings s;
  s.method = method;
  s.rtol = rtol;
  s.atol = {atol};
  s.max_steps = max_steps;
  return s;
}

void ArkodeParams::fields(FieldVisitor& v) {
  v.text("table", table);
  v.optional_number("step", step, fixed_step, positive);
  v.number("rtol", rtol, positive);
  v.number("atol", atol, positive);
  v.integer("max_steps", max_steps, at_least(1.0));
  if (!is_erk_table_name(table)) {
    const std::vector<std::string>& known = erk_table_names();
    const std::string close = closest_name(table, known);
    std::string list;
    for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
    v.invalid("table", "unknown explicit Butcher table '" + table + "'" +
                           (close.empty() ? "" : "; did you mean '" + close + "'?") +
                           " expected one of " + list);
  } else if (!fixed_step && erk_table_info(table).embedding_order == 0) {
    v.invalid("table", "table '" + table + "' has no embedded method, so it cannot adapt its "
                       "step; give a fixed \"step\"");
  }
}

ArkodeIntegrator::Settings ArkodeParams::settings() const {
  ArkodeIntegrator::Settings s;
  s.table = table;
  s.fixed_step = fixed_step ? step : 0.0;
  s.rtol = rtol;
  s.atol = {atol};
  s.max_steps = max_steps;
  return s;
}

double ArkodeKind::rhs_per_step(const Params& p) { return erk_table_info(p.table).stages; }

}  // namespace sgfpt
