// libFuzzer target: the suite parser and validation, inline descriptors (see fuzz_entry.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)sgfpt::fuzz::check_suite({reinterpret_cast<const char*>(data), size});
  return 0;
}
