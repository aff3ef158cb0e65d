#include <sgfpt/io/shortest.hpp>

#include <bit>
#include <cstdint>
#include <cstring>

#include <dragonbox/dragonbox.h>

namespace sgfpt::io {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[20] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
                                      10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
                                      100000000000ull, 1000000000000ull, 10000000000000ull,
                                      100000000000000ull, 1000000000000000ull, 10000000000000000ull,
                                      100000000000000000ull, 1000000000000000000ull,
                                      10000000000000000000ull};

// The number of decimal digits of v > 0.
int digit_count(std::uint64_t v) noexcept {
  const int t = (64 - std::countl_zero(v)) * 1233 >> 12;  // log10 from log2, maybe one short
  return t + (v >= kPow10[t]);
}

static_assert(std::endian::native == std::endian::little, "ascii8's byte order");

// The 8 decimal digits of v < 1e8, leading zeros included, as ASCII in memory order (the first
// digit in the lowest byte). SWAR: one 64-bit word's lanes are split 4+4, then 2+2, then 1+1
// digits by multiplying with reciprocals, instead of a division per digit pair.
std::uint64_t ascii8(std::uint32_t v) noexcept {
  const std::uint64_t hi = v / 10000, lo = v - hi * 10000;
  std::uint64_t w = hi | (lo << 32);  // two 32-bit lanes < 1e4, the leading digits first
  const std::uint64_t q = ((w * 5243) >> 19) & 0x0000007F0000007Full;  // lane / 100, exact below 43699
  w = q | ((w - q * 100) << 16);  // four 16-bit lanes < 100
  const std::uint64_t t = ((w * 103) >> 10) & 0x000F000F000F000Full;  // lane / 10, exact below 179
  w = t | ((w - t * 10) << 8);  // eight bytes < 10
  return w | 0x3030303030303030ull;
}

// The last 24 decimal digits of v (v < 2^64 has at most 20), leading zeros included, at out:
// three 8-digit groups whatever v's length, so no branch on it.
void digits24(char* out, std::uint64_t v) noexcept {
  const std::uint64_t top = v / 10'000'000'000'000'000ull, rest = v - top * 10'000'000'000'000'000ull;
  const std::uint64_t mid = rest / 100'000'000, low = rest - mid * 100'000'000;
  const std::uint64_t text[3] = {ascii8(static_cast<std::uint32_t>(top)),
                                 ascii8(static_cast<std::uint32_t>(mid)),
                                 ascii8(static_cast<std::uint32_t>(low))};
  std::memcpy(out, text, 24);
}

}  // namespace

char* write_shortest(char* p, double x) noexcept {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint64_t exponent_bits = (bits >> 52) & 0x7ff, fraction = bits & ((std::uint64_t{1} << 52) - 1);
  *p = '-';  // fmt writes the sign of -0 and of a negative NaN too; no branch on it
  p += bits >> 63;
  if (exponent_bits == 0x7ff || (exponent_bits == 0 && fraction == 0)) [[unlikely]] {
    if (exponent_bits == 0) {
      *p = '0';
      return p + 1;
    }
    std::memcpy(p, fraction ? "nan" : "inf", 3);
    return p + 3;
  }
  // x = significand * 10^exponent, the shortest that rounds back to x (no trailing zeros).
  const auto d = jkj::dragonbox::to_decimal(x, jkj::dragonbox::policy::sign::ignore);
  const std::uint64_t s = d.significand;
  const int n = digit_count(s), e10 = d.exponent + n - 1;  // e10: the first digit's exponent
  // The n digits once (the end of 24), then laid out by moves of constant size (no division by
  // a power of ten, which the point's place would need): what lies after the counted bytes is
  // overwritten later or past the text's end, within kShortestBufferBytes.
  char t[48] = {};
  digits24(t, s);
  const char* const dig = t + 24 - n;  // n <= 17: dig + 24 is inside t
  if (e10 >= -4 && e10 < 16) {  // fixed, as fmt's general format for doubles
    if (d.exponent >= 0) {  // an integer: the digits, then `exponent` zeros (n + exponent <= 16)
      std::memcpy(p, dig, 16);
      std::memset(p + n, '0', 15);  // ends at most at sign + 16 + 15 = 32
      return p + n + d.exponent;
    }
    if (e10 >= 0) {  // the point among the digits: e10 + 1 <= 16 before it, fewer than 17 after
      std::memcpy(p, dig, 16);
      p[e10 + 1] = '.';
      std::memcpy(p + e10 + 2, dig + e10 + 1, 16);  // ends at most at sign + 15 + 2 + 16 = 34
      return p + n + 1;
    }
    std::memcpy(p, "0.000", 5);  // 0.000ddd: 1 - e10 characters of it count
    p += 1 - e10;
    std::memcpy(p, dig, 24);  // n <= 17 count; ends at most at sign + 5 + 24 = 30
    return p + n;
  }
  // d[.ddd]e±XX, at least two exponent digits.
  *p++ = dig[0];
  if (n > 1) {
    *p = '.';
    std::memcpy(p + 1, dig + 1, 16);  // n - 1 <= 16 count
    p += n;
  }
  *p++ = 'e';
  *p++ = e10 < 0 ? '-' : '+';
  const int a = e10 < 0 ? -e10 : e10;
  if (a >= 100) *p++ = static_cast<char>('0' + a / 100);
  std::memcpy(p, kPairs + 2 * (a % 100), 2);
  return p + 2;
}

}  // namespace sgfpt::io
