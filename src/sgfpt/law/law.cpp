#include <sgfpt/law/law.hpp>

namespace sgfpt {

std::vector<std::string> joint_columns(std::string_view pattern, int n) {
  const std::size_t at = pattern.find("{}");
  if (at == std::string_view::npos) return {std::string(pattern)};
  std::vector<std::string> out;
  for (int j = 1; j <= n; ++j) {
    out.push_back(std::string(pattern.substr(0, at)) + std::to_string(j) +
                  std::string(pattern.substr(at + 2)));
  }
  return out;
}

}  // namespace sgfpt
