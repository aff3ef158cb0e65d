// libFuzzer target: the experiment descriptor parser and validation (see fuzz_entry.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sgfpt::fuzz::check_descriptor({reinterpret_cast<const char*>(data), size});
  return 0;
}
