#include <sgfpt/sigmoid/sigmoid_registry.hpp>

#include <sgfpt/kind_table.hpp>

namespace sgfpt {
namespace {

registry_detail::KindTable<SigmoidEntry>& table() {
  static registry_detail::KindTable<SigmoidEntry> t(register_builtin_sigmoids, "sigmoid kind");
  return t;
}

}  // namespace

bool register_sigmoid(SigmoidEntry e) { return table().add(std::move(e)); }
const SigmoidEntry* find_sigmoid(std::string_view name) { return table().find(name); }
std::vector<std::string> sigmoid_names() { return table().names(); }

}  // namespace sgfpt
