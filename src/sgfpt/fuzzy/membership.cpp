#include <sgfpt/fuzzy/membership.hpp>

#include <stdexcept>

#include <sgfpt/kind_table.hpp>

namespace sgfpt {
namespace {

registry_detail::KindTable<MembershipEntry>& table() {
  static registry_detail::KindTable<MembershipEntry> t(register_builtin_memberships, "membership");
  return t;
}

}  // namespace

bool register_membership(MembershipEntry e) { return table().add(std::move(e)); }
const MembershipEntry* find_membership(std::string_view name) { return table().find(name); }
std::vector<std::string> membership_names() { return table().names(); }

std::string resolve_membership(MembershipConfig& m, double spacing) {
  const MembershipEntry* e = find_membership(m.kind);
  if (e == nullptr) throw std::invalid_argument("unknown membership '" + m.kind + "'");
  return e->resolve(m.params, spacing);
}

}  // namespace sgfpt
