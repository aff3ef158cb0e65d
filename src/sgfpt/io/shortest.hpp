/// @file
/// Doubles as text for series.csv, fast: the bytes of fmt::format("{}", x) (the shortest text
/// that reads back as x; fixed notation for decimal exponents -4 … 15, else d.ddde±XX), by
/// Dragonbox and eight digits per multiply-and-shift sequence instead of fmt's format-string
/// machinery.
#pragma once

namespace sgfpt::io {

/// At least the most characters of write_shortest's text: the longest are 24, "-", 17 digits,
/// "." and "e-308" (the fixed forms: at most "-0.000" and 17 digits, 23).
inline constexpr int kShortestMaxChars = 25;

/// The bytes write_shortest may write at p: it lays its text out by moves of constant size, the
/// longest ending 34 bytes after p (a sign, 16 digits and a point before the last 16 bytes).
inline constexpr int kShortestBufferBytes = 34;

/// Writes x at p as fmt::format("{}", x) does ("nan", "-nan", "inf", "-inf", "0", "-0"
/// included) and returns the end of the text; p must have kShortestBufferBytes writable bytes
/// (what lies after the text is overwritten).
char* write_shortest(char* p, double x) noexcept;

}  // namespace sgfpt::io
