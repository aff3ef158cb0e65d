/// @file
/// The document `sgfpt report` writes, independent of its two renderings: report.md (figures by
/// relative path) and report.html (self-contained: figures embedded as data URIs, inline CSS, no
/// script, no external reference). Every text is plain text taken from files; the renderers
/// escape it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sgfpt::plot {

/// A table; cells are kept as the file wrote them (numbers are never reformatted).
struct DocTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// One item of a section: a paragraph, a table, a figure (a PNG in the report's directory, by
/// its name there) or a collapsible block of preformatted text (a JSON file).
struct DocItem {
  enum class Kind { paragraph, table, figure, code };
  Kind kind = Kind::paragraph;
  std::string text;     ///< paragraph: the text; figure: the file name; code: the text shown
  std::string summary;  ///< code: the line shown while collapsed
  DocTable table;       ///< table

  static DocItem paragraph(std::string text);
  static DocItem of_table(DocTable t);
  static DocItem figure(std::string file);
  static DocItem code(std::string summary, std::string text);
};

struct DocSection {
  std::string id;     ///< the HTML section's id (a fixed ASCII word, not taken from files)
  std::string title;
  std::vector<DocItem> items;
};

struct Doc {
  std::string title;
  std::vector<std::string> intro;  ///< paragraphs under the title
  std::vector<DocSection> sections;
};

/// `text` with & < > " ' as HTML character references.
std::string html_escape(const std::string& text);
/// Standard base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

/// report.md: figures as `![name](name)` relative to the directory.
std::string render_markdown(const Doc& doc);
/// report.html: the figures read from `dir` and embedded as data:image/png URIs. Throws
/// PlotInputError when a figure cannot be read or is not a PNG.
std::string render_html(const Doc& doc, const std::filesystem::path& dir);

}  // namespace sgfpt::plot
