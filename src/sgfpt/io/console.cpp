#include <sgfpt/io/console.hpp>

namespace sgfpt::io {

void print_quietly(std::FILE* f, std::string_view text) noexcept {
  if (!text.empty()) (void)std::fwrite(text.data(), 1, text.size(), f);
  (void)std::fflush(f);
  std::clearerr(f);
}

}  // namespace sgfpt::io
