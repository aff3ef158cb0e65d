// A small reader of the report.html `sgfpt report` writes, for tests/test_report.cpp: whether the
// structural tags are balanced, its tables (caption, header cells, body row count), its figures
// (data-file name, base64 payload) and its collapsible blocks, with entities decoded.
#pragma once

#include <cctype>
#include <cstdint>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace report_test {

// The eight bytes every PNG file starts with.
inline const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

// The first problem with the nesting of the tags that must be balanced, or "". Scanned by hand:
// std::regex recurses per character and overflows the stack on an embedded image.
inline std::string unbalanced(const std::string& html) {
  static const std::set<std::string> tracked = {"html", "head", "body", "main", "table", "thead", "tbody", "tr", "td",
                                                "th", "details", "summary", "section", "figure", "caption", "pre"};
  std::vector<std::string> open;
  for (size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at + 1)) {
    const bool closing = at + 1 < html.size() && html[at + 1] == '/';
    size_t i = at + 1 + closing;
    std::string name;
    while (i < html.size() && std::isalnum(static_cast<unsigned char>(html[i]))) name += html[i++];
    if (!tracked.count(name)) continue;
    if (html.find('>', i) == std::string::npos) return "<" + name + " unterminated";
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes " + (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
      open.pop_back();
    } else {
      open.push_back(name);
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

inline std::string unescape(const std::string& s) {
  static const std::map<std::string, std::string> entities = {
      {"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}};
  std::string out;
  for (size_t i = 0; i < s.size();) {
    bool done = false;
    if (s[i] == '&')
      for (const auto& [e, c] : entities)
        if (s.compare(i, e.size(), e) == 0) {
          out += c;
          i += e.size();
          done = true;
          break;
        }
    if (!done) out += s[i++];
  }
  return out;
}

struct HtmlTable {
  std::string caption;
  std::vector<std::string> header;
  size_t rows = 0;
  std::vector<std::vector<std::string>> cells;
};

inline std::vector<std::string> cells_of(const std::string& row, const char* tag) {
  std::vector<std::string> out;
  const std::regex cell(std::string("<") + tag + ">([^<]*)</" + tag + ">");
  for (auto it = std::sregex_iterator(row.begin(), row.end(), cell); it != std::sregex_iterator(); ++it)
    out.push_back(unescape((*it)[1]));
  return out;
}

inline std::vector<HtmlTable> tables(const std::string& html) {
  std::vector<HtmlTable> out;
  for (size_t at = html.find("<table>"); at != std::string::npos; at = html.find("<table>", at + 1)) {
    const size_t end = html.find("</table>", at);
    const std::string t = html.substr(at, end - at);
    HtmlTable h;
    if (const size_t c = t.find("<caption>"); c != std::string::npos)
      h.caption = unescape(t.substr(c + 9, t.find("</caption>", c) - c - 9));
    const size_t thead = t.find("<thead>"), tbody = t.find("<tbody>");
    if (thead == std::string::npos || tbody == std::string::npos) continue;
    h.header = cells_of(t.substr(thead, tbody - thead), "th");
    const std::string body = t.substr(tbody);
    for (size_t r = body.find("<tr>"); r != std::string::npos; r = body.find("<tr>", r + 1)) {
      h.cells.push_back(cells_of(body.substr(r, body.find("</tr>", r) - r), "td"));
      ++h.rows;
    }
    out.push_back(std::move(h));
  }
  return out;
}

struct HtmlFigure {
  std::string file, base64;
};

inline std::vector<HtmlFigure> figures(const std::string& html) {
  std::vector<HtmlFigure> out;
  const std::string open = "<figure data-file=\"", data = "<img src=\"data:image/png;base64,";
  for (size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const size_t name = at + open.size(), name_end = html.find('"', name);
    HtmlFigure f{unescape(html.substr(name, name_end - name)), ""};
    if (html.compare(name_end + 2, data.size(), data) == 0) {
      const size_t b = name_end + 2 + data.size();
      f.base64 = html.substr(b, html.find('"', b) - b);
    }
    out.push_back(std::move(f));
  }
  return out;
}

// The text of each <details>: its summary and its <pre>, decoded.
inline std::map<std::string, std::string> details(const std::string& html) {
  std::map<std::string, std::string> out;
  const std::string open = "<details><summary>";
  for (size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
    const size_t s = at + open.size(), s_end = html.find("</summary>", s);
    const size_t pre = html.find("<pre>", s_end), end = html.find("</details>", s_end);
    if (s_end == std::string::npos || pre == std::string::npos || pre > end) continue;
    const size_t pre_end = html.find("</pre>", pre);
    out[unescape(html.substr(s, s_end - s))] = unescape(html.substr(pre + 5, pre_end - pre - 5));
  }
  return out;
}

inline std::string decode_base64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    const int v = value(c);
    if (v < 0) break;  // '=' padding
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

}  // namespace report_test
