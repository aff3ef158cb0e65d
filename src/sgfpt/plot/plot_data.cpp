#include <sgfpt/plot/plot_data.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/run_writer.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>

namespace sgfpt::plot {
using namespace sgfpt::io;  // the layer below
namespace fs = std::filesystem;

namespace {

constexpr const char* kStopped = "while the data were read";

// Polls the stop every 4096 lines (each a few hundred bytes).
void poll(std::size_t line) {
  if ((line & 4095) == 0) throw_if_interrupted(kStopped);
}

// In 1 MiB pieces, so that a signal stops the reading of a series of gigabytes.
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PlotInputError(fmt::format("cannot read {}", file.string()));
  std::string text;
  std::vector<char> piece(std::size_t{1} << 20);
  while (in.read(piece.data(), static_cast<std::streamsize>(piece.size())) || in.gcount() > 0) {
    text.append(piece.data(), static_cast<std::size_t>(in.gcount()));
    throw_if_interrupted(kStopped);
  }
  if (in.bad()) throw PlotInputError(fmt::format("cannot read {}", file.string()));
  return text;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

std::optional<size_t> Table::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

size_t Table::require(const std::string& name) const {
  if (auto i = column(name)) return *i;
  throw PlotInputError(fmt::format("{}: no column '{}'", file, name));
}

Table read_table(const fs::path& file) {
  std::istringstream in(read_text(file));
  Table t;
  t.file = file.string();
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    poll(++number);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = split_fields(line);
    if (t.header.empty()) {
      t.header = std::move(fields);
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw PlotInputError(fmt::format("{}:{}: {} fields, the header has {}", t.file, number,
                                       fields.size(), t.header.size()));
    }
    t.rows.push_back(std::move(fields));
  }
  if (t.header.empty()) throw PlotInputError(fmt::format("{}: empty file, expected a header", t.file));
  return t;
}

bool has_data_row(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PlotInputError(fmt::format("cannot read {}", file.string()));
  int lines = 0;
  for (std::string line; lines < 2 && std::getline(in, line);)
    if (!line.empty() && line != "\r") ++lines;
  return lines == 2;
}

std::optional<double> to_number(const std::string& field) {
  if (field.empty()) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

nlohmann::json read_json(const fs::path& file) {
  try {
    return read_json_file(file, "JSON file");
  } catch (const DescriptorError& e) {
    std::string message;
    for (const Issue& i : e.issues())
      message += (message.empty() ? "" : "; ") + (i.pointer.empty() ? i.message : to_string(i));
    throw PlotInputError(message);
  }
}

std::optional<std::pair<double, double>> time_span(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string line, first, last;
  bool header = true;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    poll(number);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (header) {
      header = false;
      continue;
    }
    if (first.empty()) first = line;
    last = line;
  }
  if (first.empty()) return std::nullopt;
  const auto t0 = to_number(split_fields(first).front()), t1 = to_number(split_fields(last).front());
  if (!t0 || !t1) return std::nullopt;
  return std::make_pair(*t0, *t1);
}

void downsample_csv(const fs::path& from, const fs::path& to, size_t every) {
  std::istringstream in(read_text(from));
  std::string out, line, last;
  size_t row = 0;
  bool header = true, last_written = false;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    poll(number);
    if (line.empty()) continue;
    if (header) {
      out += line + '\n';
      header = false;
      continue;
    }
    last_written = row % every == 0;
    if (last_written) out += line + '\n';
    last = line;
    ++row;
  }
  if (header) throw PlotInputError(fmt::format("{}: empty file, expected a header", from.string()));
  if (!last_written && !last.empty()) out += last + '\n';
  write_file_atomically(to, out);
}

}  // namespace sgfpt::plot
