#include <sgfpt/plot/report_doc_internal.hpp>

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/printable.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/plot/report_internal.hpp>

namespace sgfpt::plot {
namespace fs = std::filesystem;

DocItem DocItem::paragraph(std::string text) {
  DocItem i;
  i.text = std::move(text);
  return i;
}
DocItem DocItem::of_table(DocTable t) {
  DocItem i;
  i.kind = Kind::table;
  i.table = std::move(t);
  return i;
}
DocItem DocItem::figure(std::string file) {
  DocItem i;
  i.kind = Kind::figure;
  i.text = std::move(file);
  return i;
}
DocItem DocItem::code(std::string summary, std::string text) {
  DocItem i;
  i.kind = Kind::code;
  i.summary = std::move(summary);
  i.text = std::move(text);
  return i;
}

namespace {

// Text from a file with its control characters (but tab and line breaks) and invalid UTF-8 shown
// as \xNN (io::printable): raw they are invalid in HTML (NUL, U+0001 ...) or garble a viewer.
std::string visible(const std::string& text) {
  std::string out;
  std::size_t begin = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != '\n' && text[i] != '\r' && text[i] != '\t') continue;
    out += io::printable(std::string_view(text).substr(begin, i - begin));
    if (i < text.size()) out += text[i];
    begin = i + 1;
  }
  return out;
}

}  // namespace

std::string html_escape(const std::string& raw) {
  const std::string text = visible(raw);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) | static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0u);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += two ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// Plain text as Markdown text: the characters that would start markup or raw HTML escaped (a
// file's text must not become a link, an image or a tag in a renderer).
std::string md_text(const std::string& raw, bool in_table) {
  std::string out;
  for (char c : visible(raw)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\\': case '`': case '*': case '[': case ']': case '!': case '#':
        out += '\\';
        out += c;
        break;
      case '|': out += in_table ? "\\|" : "|"; break;
      case '\n': out += in_table ? " " : "\n"; break;
      case '\r': break;
      default: out += c;
    }
  }
  return out;
}

// A file name as a Markdown link target: percent-encoded outside a safe set.
std::string md_target(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '/') out += static_cast<char>(c);
    else out += fmt::format("%{:02X}", c);
  }
  return out;
}

// A code fence longer than any run of backticks in the text.
std::string fence_for(const std::string& text) {
  size_t longest = 0, run = 0;
  for (char c : text) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return std::string(std::max<size_t>(3, longest + 1), '`');
}

void md_table(std::string& out, const DocTable& t) {
  if (!t.caption.empty()) out += "**" + md_text(t.caption, false) + "**\n\n";
  auto row = [&out](const std::vector<std::string>& cells) {
    out += "|";
    for (const std::string& c : cells) {  // appended piecewise: GCC 12 -O3 warns falsely on " " + s
      out += ' ';
      out += md_text(c, true);
      out += " |";
    }
    out += "\n";
  };
  row(t.header);
  out += "|";
  for (size_t i = 0; i < t.header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : t.rows) row(r);
  out += "\n";
}

// A figure, through the bounded reader: figure_files judged it, but it may have changed since.
std::string read_figure(const fs::path& file) {
  try {
    return io::read_input_file(file, "figure", static_cast<std::size_t>(kMaxFigureBytes));
  } catch (const io::DescriptorError& e) {
    throw PlotInputError(e.issues().front().message);
  }
}

// No script, no fetch of anything: the Content-Security-Policy says so to the browser too.
constexpr const char* kHead = R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'">
<meta name="viewport" content="width=device-width, initial-scale=1">
)";

constexpr const char* kStyle = R"(<style>
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 0; color: #1a1a1a; background: #fff; }
main { max-width: 1250px; margin: 0 auto; padding: 1.5em 2em 3em; }
h1 { font-size: 1.7em; margin-bottom: 0.3em; }
h2 { font-size: 1.3em; border-bottom: 2px solid #0072b2; padding-bottom: 0.2em; margin-top: 1.8em; }
p.intro { color: #444; margin: 0.3em 0; }
.scroll { overflow-x: auto; margin: 0.8em 0 1.4em; }
table { border-collapse: collapse; font-size: 0.85em; }
caption { text-align: left; font-weight: bold; padding: 0.3em 0; white-space: nowrap; }
th, td { border: 1px solid #c8c8c8; padding: 0.25em 0.55em; text-align: left; white-space: nowrap; }
td { font-family: "DejaVu Sans Mono", monospace; }
thead th { background: #e8f1f8; }
tbody tr:nth-child(even) { background: #f6f6f6; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
details { margin: 0.6em 0; border: 1px solid #ccc; border-radius: 4px; padding: 0.4em 0.8em; }
summary { cursor: pointer; font-weight: bold; }
pre { font-size: 0.8em; overflow-x: auto; background: #f6f6f6; padding: 0.6em; }
</style>
</head>
)";

void html_table(std::string& out, const DocTable& t) {
  out += "<div class=\"scroll\"><table>\n";
  if (!t.caption.empty()) out += "<caption>" + html_escape(t.caption) + "</caption>\n";
  out += "<thead><tr>";
  for (const std::string& h : t.header) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& r : t.rows) {
    out += "<tr>";
    for (const std::string& c : r) out += "<td>" + html_escape(c) + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody>\n</table></div>\n";
}

}  // namespace

std::string render_markdown(const Doc& doc) {
  std::string out = "# " + md_text(doc.title, true) + "\n\n";
  for (const std::string& p : doc.intro) out += md_text(p, false) + "\n\n";
  for (const DocSection& s : doc.sections) {
    out += "## " + md_text(s.title, true) + "\n\n";
    for (const DocItem& i : s.items) {
      switch (i.kind) {
        case DocItem::Kind::paragraph: out += md_text(i.text, false) + "\n\n"; break;
        case DocItem::Kind::table: md_table(out, i.table); break;
        case DocItem::Kind::figure:
          out += "![" + md_text(i.text, true) + "](" + md_target(i.text) + ")\n\n";
          break;
        case DocItem::Kind::code: {
          const std::string text = visible(i.text), fence = fence_for(text);
          out += "<details><summary>" + html_escape(i.summary) + "</summary>\n\n" + fence + "json\n" +
                 text + (text.ends_with('\n') ? "" : "\n") + fence + "\n\n</details>\n\n";
          break;
        }
      }
    }
  }
  return out;
}

std::string render_html(const Doc& doc, const fs::path& dir) {
  std::string out = kHead;
  out += "<title>" + html_escape(doc.title) + "</title>\n";
  out += kStyle;
  out += "<body>\n<main>\n<h1>" + html_escape(doc.title) + "</h1>\n";
  for (const std::string& p : doc.intro) out += "<p class=\"intro\">" + html_escape(p) + "</p>\n";
  out += "<nav>";  // the sections at a glance, before the long tables
  for (size_t i = 0; i < doc.sections.size(); ++i)
    out += std::string(i ? " · " : "") + "<a href=\"#" + html_escape(doc.sections[i].id) + "\">" +
           html_escape(doc.sections[i].title) + "</a>";
  out += "</nav>\n";
  for (const DocSection& s : doc.sections) {
    out += "<section id=\"" + html_escape(s.id) + "\">\n<h2>" + html_escape(s.title) + "</h2>\n";
    for (const DocItem& i : s.items) {
      switch (i.kind) {
        case DocItem::Kind::paragraph: out += "<p>" + html_escape(i.text) + "</p>\n"; break;
        case DocItem::Kind::table: html_table(out, i.table); break;
        case DocItem::Kind::figure: {
          const std::string png = read_figure(dir / i.text);
          if (!png.starts_with("\x89PNG\r\n\x1a\n"))
            throw PlotInputError(fmt::format("{} is not a PNG image", (dir / i.text).string()));
          out += "<figure data-file=\"" + html_escape(i.text) + "\"><img src=\"data:image/png;base64," +
                 base64(png) + "\" alt=\"" + html_escape(i.text) + "\"><figcaption>" +
                 html_escape(i.text) + "</figcaption></figure>\n";
          break;
        }
        case DocItem::Kind::code:
          out += "<details><summary>" + html_escape(i.summary) + "</summary>\n<pre>" +
                 html_escape(i.text) + "</pre>\n</details>\n";
          break;
      }
    }
    out += "</section>\n";
  }
  out += "</main>\n</body>\n</html>\n";
  return out;
}

}  // namespace sgfpt::plot
