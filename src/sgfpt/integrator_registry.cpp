#include <sgfpt/integrator_registry.hpp>

#include <stdexcept>

#include <sgfpt/config.hpp>
#include <sgfpt/kind_table.hpp>

namespace sgfpt {
namespace {

registry_detail::KindTable<IntegratorEntry>& table() {
  static registry_detail::KindTable<IntegratorEntry> t(register_integrator_builtins,
                                                       "integrator");
  return t;
}

}  // namespace

void integrator_detail::wrong_params(std::string_view kind) {
  throw std::logic_error("the parameters are not those of integrator '" + std::string(kind) + "'");
}

bool register_integrator(IntegratorEntry e) { return table().add(std::move(e)); }
const IntegratorEntry* find_integrator(std::string_view name) { return table().find(name); }
std::vector<std::string> integrator_names() { return table().names(); }

std::optional<double> fixed_step(const IntegratorConfig& i) {
  const IntegratorEntry* e = find_integrator(i.kind);
  if (e == nullptr || i.params.empty()) return std::nullopt;
  return e->fixed_step(i.params);
}

}  // namespace sgfpt
