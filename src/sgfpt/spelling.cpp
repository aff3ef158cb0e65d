#include <sgfpt/spelling.hpp>

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

namespace sgfpt {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_name(const std::string& key, const std::vector<std::string>& known) {
  const std::string k = lower(key);
  std::string best;
  std::size_t best_distance = 3;  // only distances <= 2 qualify
  for (const std::string& candidate : known) {
    const std::string c = lower(candidate);
    if (c == k) return candidate;
    const std::size_t d = levenshtein(k, c);
    if (d < best_distance && d < k.size() && d < c.size()) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}


}  // namespace sgfpt
