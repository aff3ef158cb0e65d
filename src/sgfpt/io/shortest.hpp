/// @file
/// Doubles as text for series.csv, fast: the bytes of fmt::format("{}", x) (the shortest text
/// that reads back as x; fixed notation for decimal exponents -4 … 15, else d.ddde±XX), by
/// Dragonbox and eight digits per multiply-and-shift sequence instead of fmt's format-string
/// machinery.
#pragma once

namespace sgfpt::io {

/// The most characters write_shortest writes: "-", 17 digits, ".", "e-308" and the fixed form's
/// longest, "-0.0001" followed by 17 digits.
inline constexpr int kShortestMaxChars = 25;

/// The bytes write_shortest may write at p: it lays its text out by moves of constant size, the
/// longest ending 34 bytes after p (a sign, 16 digits and a point before the last 16 bytes).
inline constexpr int kShortestBufferBytes = 34;

/// Writes x at p as fmt::format("{}", x) does ("nan", "-nan", "inf", "-inf", "0", "-0"
/// included) and returns the end of the text; p must have kShortestBufferBytes writable bytes
/// (what lies after the text is overwritten).
char* write_shortest(char* p, double x) noexcept;

}  // namespace sgfpt::io
