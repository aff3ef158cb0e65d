// io::write_shortest against fmt::format("{}") itself (the bytes series.csv always had): every
// edge case and 1e7 random doubles of every exponent.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sgfpt/io/shortest.hpp>

namespace {

std::string ours(double x) {
  char buf[sgfpt::io::kShortestBufferBytes];
  std::memset(buf, '#', sizeof buf);
  char* end = sgfpt::io::write_shortest(buf, x);
  EXPECT_LE(end - buf, sgfpt::io::kShortestMaxChars) << fmt::format("{}", x);
  return std::string(buf, end);
}

double from_bits(std::uint64_t b) {
  double x = 0;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace

TEST(Shortest, EdgeCasesAreFmtsBytes) {
  using L = std::numeric_limits<double>;
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, L::infinity(), -L::infinity(), L::quiet_NaN(),
                            -L::quiet_NaN(), L::denorm_min(), -L::denorm_min(), L::min(), L::max(),
                            L::lowest(), L::epsilon(), 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0,
                            9007199254740992.0, 9007199254740993.0, 123456789012345678.0,
                            9999999999999998.0, 0.0001, 0.00001, 0.000123456789, 1e15, 1e16,
                            999999999999999.9, 1e-4 * (1 - 1e-16), 5e-324, 2.2250738585072009e-308,
                            1.7976931348623157e308, 4.9406564584124654e-324};
  for (int k = -324; k <= 308; ++k) {  // every power of ten and its neighbours
    const double p = std::pow(10.0, k);
    for (double x : {p, std::nextafter(p, 0.0), std::nextafter(p, L::infinity()), 2 * p, 5 * p, 9.5 * p})
      xs.push_back(x);
  }
  for (int k = -1074; k <= 1023; ++k) xs.push_back(std::ldexp(1.0, k));  // every power of two
  for (std::uint64_t b = 1; b < 4096; ++b) xs.push_back(from_bits(b));  // the first subnormals
  const std::uint64_t payloads[] = {0x7ff8000000000001ull, 0xfff0000000000001ull, 0x7ff0000000000001ull};
  for (std::uint64_t b : payloads) xs.push_back(from_bits(b));  // NaNs of other payloads
  long checked = 0;
  for (double x : xs)
    for (double y : {x, -x}) {
      ASSERT_EQ(ours(y), fmt::format("{}", y)) << "bits " << std::hex << [&] {
        std::uint64_t b = 0;
        std::memcpy(&b, &y, sizeof b);
        return b;
      }();
      ++checked;
    }
  EXPECT_GT(checked, 8000);
}

TEST(Shortest, TenMillionRandomDoublesAreFmtsBytes) {
  std::mt19937_64 rng(20261217);
  // Uniform bit patterns cover every exponent; uniform values in [0, 1) and small integers are
  // the numbers a series holds.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long mismatches = 0;
  std::string first;
#if defined(__SANITIZE_ADDRESS__)
  constexpr long kCount = 1'000'000;  // the asan tree checks memory, the Release tree the 1e7
#else
  constexpr long kCount = 10'000'000;
#endif
  for (long i = 0; i < kCount; ++i) {
    double x = 0;
    switch (i % 4) {
      case 0: case 1: x = from_bits(rng()); break;
      case 2: x = unit(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20); break;
      default: x = static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000) / 1000.0;
    }
    const std::string a = ours(x), b = fmt::format("{}", x);
    if (a != b && mismatches++ == 0) first = a + " vs fmt " + b;
  }
  EXPECT_EQ(mismatches, 0) << first;
}
