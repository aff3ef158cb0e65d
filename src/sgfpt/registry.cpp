#include <sgfpt/registry.hpp>

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>

namespace sgfpt {
namespace {

template <class Entry>
struct Table {
  std::map<std::string, Entry, std::less<>> entries;
  std::mutex mutex;
};

Table<PlantEntry>& plants() {
  static Table<PlantEntry> t;
  return t;
}
Table<LawEntry>& laws() {
  static Table<LawEntry> t;
  return t;
}

// The built-ins are registered on first use, not by static initialisers, so that a static
// library's registrations are never dropped by the linker.
void ensure_builtins() {
  static std::once_flag once;
  std::call_once(once, register_builtins);
}

template <class Entry>
bool add(Table<Entry>& t, Entry e, const char* what) {
  std::lock_guard lock(t.mutex);
  const std::string name = e.name;
  if (!t.entries.emplace(name, std::move(e)).second)
    throw std::logic_error(std::string("a ") + what + " named '" + name + "' is already registered");
  return true;
}

template <class Entry>
const Entry* find(Table<Entry>& t, std::string_view name) {
  ensure_builtins();
  std::lock_guard lock(t.mutex);
  const auto it = t.entries.find(name);
  return it == t.entries.end() ? nullptr : &it->second;  // map nodes are stable
}

template <class Entry>
std::vector<std::string> names(Table<Entry>& t) {
  ensure_builtins();
  std::lock_guard lock(t.mutex);
  std::vector<std::string> out;
  for (const auto& [name, e] : t.entries) out.push_back(name);
  return out;
}

}  // namespace

bool register_plant(PlantEntry e) { return add(plants(), std::move(e), "plant"); }
bool register_law(LawEntry e) { return add(laws(), std::move(e), "control law"); }
const PlantEntry* find_plant(std::string_view name) { return find(plants(), name); }
const LawEntry* find_law(std::string_view name) { return find(laws(), name); }
std::vector<std::string> plant_names() { return names(plants()); }
std::vector<std::string> law_names() { return names(laws()); }

}  // namespace sgfpt
