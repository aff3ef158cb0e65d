#include <sgfpt/integrator_registry.hpp>

#include <sgfpt/config.hpp>

#include <atomic>
#include <deque>
#include <mutex>
#include <stdexcept>

namespace sgfpt {
namespace {

struct Registered {
  IntegratorEntry entry;
  bool builtin = false;
};

struct Table {
  std::deque<Registered> entries;  // a deque: find()'s pointers stay valid as it grows
  std::mutex mutex;
};

// Set while this thread registers the built-ins (reset by a guard, also when one throws).
thread_local bool t_registering_builtins = false;

Table& table() {
  static Table t;
  return t;
}

// The built-ins are registered on first use, not by static initialisers, so that a static
// library's registrations are never dropped by the linker. An extension's registration (a
// static initialiser) loads them first, so a built-in's name is never taken by an extension.
void ensure_builtins() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct Guard {
      Guard() { t_registering_builtins = true; }
      ~Guard() { t_registering_builtins = false; }
    } guard;
    register_integrator_builtins();
  });
}

}  // namespace

void integrator_detail::wrong_params(std::string_view kind) {
  throw std::logic_error("the parameters are not those of integrator '" + std::string(kind) + "'");
}

bool register_integrator(IntegratorEntry e) {
  if (!t_registering_builtins) ensure_builtins();
  Table& t = table();
  std::lock_guard lock(t.mutex);
  for (const Registered& r : t.entries)
    if (r.entry.name == e.name)
      throw std::logic_error("an integrator named '" + e.name + "' is already registered");
  t.entries.push_back({std::move(e), t_registering_builtins});
  return true;
}

const IntegratorEntry* find_integrator(std::string_view name) {
  ensure_builtins();
  Table& t = table();
  std::lock_guard lock(t.mutex);
  for (const Registered& r : t.entries)
    if (r.entry.name == name) return &r.entry;
  return nullptr;
}

std::optional<double> fixed_step(const IntegratorConfig& i) {
  const IntegratorEntry* e = find_integrator(i.kind);
  if (e == nullptr || i.params.empty()) return std::nullopt;
  return e->fixed_step(i.params);
}

std::vector<std::string> integrator_names() {
  ensure_builtins();
  Table& t = table();
  std::lock_guard lock(t.mutex);
  std::vector<std::string> out;
  for (bool builtin : {true, false})
    for (const Registered& r : t.entries)
      if (r.builtin == builtin) out.push_back(r.entry.name);
  return out;
}

}  // namespace sgfpt
