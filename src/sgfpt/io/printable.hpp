/// @file
/// Text from input files made safe to print: a key, a name or a value quoted in a message must
/// not move the cursor, clear the screen or retitle the terminal, nor forge a line of output.
#pragma once

#include <string>
#include <string_view>

namespace sgfpt::io {

/// `text` with every byte below 0x20, 0x7f and every byte of invalid UTF-8 written as `\xNN`
/// (two hex digits, lower case, as Python and C write them); valid UTF-8 is kept as it is, except the C1 controls U+0080 to
/// U+009F, which some terminals obey as escape sequences (written as their two bytes, `\xc2\x9b`).
/// The result holds only printable characters, so printable(printable(s)) == printable(s).
inline std::string printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  const auto escape = [&out](unsigned char b) {
    out += "\\x";
    out += kHex[b >> 4];
    out += kHex[b & 15];
  };
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const auto continuation = [&](std::size_t i) { return i < text.size() && (byte(i) & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = byte(i);
    if (b < 0x80) {
      if (b < 0x20 || b == 0x7f) escape(b);
      else out += static_cast<char>(b);
      ++i;
      continue;
    }
    // The length of a well-formed sequence starting here (RFC 3629: no overlong form, no
    // surrogate, nothing above U+10FFFF), or 0.
    std::size_t n = 0;
    if (b >= 0xC2 && b <= 0xDF) {
      n = continuation(i + 1) ? 2 : 0;
    } else if (b >= 0xE0 && b <= 0xEF) {
      const unsigned char lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
      n = i + 1 < text.size() && byte(i + 1) >= lo && byte(i + 1) <= hi && continuation(i + 2) ? 3 : 0;
    } else if (b >= 0xF0 && b <= 0xF4) {
      const unsigned char lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
      n = i + 1 < text.size() && byte(i + 1) >= lo && byte(i + 1) <= hi && continuation(i + 2) &&
                  continuation(i + 3) ? 4 : 0;
    }
    if (n == 0) {  // invalid: this byte alone, then resynchronise on the next
      escape(b);
      ++i;
    } else if (n == 2 && b == 0xC2 && byte(i + 1) < 0xA0) {  // a C1 control
      escape(b);
      escape(byte(i + 1));
      i += 2;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

/// printable() of each line of `text`, its line breaks kept: a message sgfpt composed of several
/// lines (a list of paths) whose parts from input were made printable where they were quoted.
inline std::string printable_lines(std::string_view text) {
  std::string out;
  for (std::size_t at = 0;;) {
    const std::size_t end = text.find('\n', at);
    out += printable(text.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
    if (end == std::string_view::npos) return out;
    out += '\n';
    at = end + 1;
  }
}

}  // namespace sgfpt::io
