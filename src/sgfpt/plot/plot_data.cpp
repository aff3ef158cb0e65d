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

std::ifstream open_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw PlotInputError(fmt::format("cannot read {}", file.string()));
  return in;
}

// The records of a CSV file as sgfpt writes them (io/csv.hpp, RFC 4180): a field that starts
// with a quote is quoted and may hold commas, line breaks and doubled quotes; a record ends at a
// line break (\n or \r\n) outside quotes; blank lines are skipped.
class CsvReader {
 public:
  CsvReader(std::istream& in, const fs::path& file) : in_(in), file_(file.string()) {}

  // The next record's fields (and, when asked, its text without the line break); false at the
  // end. Throws PlotInputError for a quoted field the file leaves open, or a read error.
  bool next(std::vector<std::string>& fields, std::string* raw = nullptr) {
    // A series of gigabytes takes a while: a signal stops its reading (every 4096 records).
    if ((++records_ & 4095) == 0) throw_if_interrupted("while the data were read");
    std::streambuf& sb = *in_.rdbuf();
    for (;;) {
      start_ = line_;
      fields.assign(1, std::string());
      if (raw) raw->clear();
      enum { field_start, unquoted, quoted, closed } state = field_start;
      bool blank = true, ended = false;
      for (int c = sb.sbumpc(); c != std::char_traits<char>::eof(); c = sb.sbumpc()) {
        const char ch = static_cast<char>(c);
        if (state == quoted) {
          if (raw) raw->push_back(ch);
          if (ch == '"') state = closed;
          else fields.back() += ch;
          if (ch == '\n') ++line_;
          continue;
        }
        if (ch == '\n' || (ch == '\r' && sb.sgetc() == '\n')) {
          if (ch == '\r') sb.sbumpc();
          ++line_;
          ended = true;
          break;
        }
        if (raw) raw->push_back(ch);
        blank = false;
        if (ch == '"' && state == closed) {  // "" inside a quoted field
          fields.back() += '"';
          state = quoted;
        } else if (ch == '"' && state == field_start) {
          state = quoted;
        } else if (ch == ',') {
          fields.emplace_back();
          state = field_start;
        } else {  // unquoted text (after a closing quote too, as lenient readers keep it)
          fields.back() += ch;
          if (state == field_start) state = unquoted;
        }
      }
      if (in_.bad()) throw PlotInputError(fmt::format("cannot read {}", file_));
      if (state == quoted)
        throw PlotInputError(fmt::format("{}:{}: a quoted field is not closed before the end of the file",
                                         file_, start_));
      if (!blank) return true;
      if (!ended) return false;  // the end of the file
    }
  }

  // The line the last record began on (1-based).
  std::size_t line() const { return start_; }

 private:
  std::istream& in_;
  std::string file_;
  std::size_t line_ = 1, start_ = 1, records_ = 0;
};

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
  std::ifstream in = open_text(file);
  CsvReader records(in, file);
  Table t;
  t.file = file.string();
  if (!records.next(t.header)) throw PlotInputError(fmt::format("{}: empty file, expected a header", t.file));
  for (std::vector<std::string> fields; records.next(fields);) {
    if (fields.size() != t.header.size()) {
      throw PlotInputError(fmt::format("{}:{}: {} fields, the header has {}", t.file, records.line(),
                                       fields.size(), t.header.size()));
    }
    t.rows.push_back(std::move(fields));
  }
  return t;
}

std::vector<std::string> read_header(const fs::path& file) {
  std::ifstream in = open_text(file);
  std::vector<std::string> header;
  if (!CsvReader(in, file).next(header)) throw PlotInputError(fmt::format("{}: empty file, expected a header", file.string()));
  return header;
}

bool has_data_row(const fs::path& file) {
  std::ifstream in = open_text(file);
  CsvReader records(in, file);
  std::vector<std::string> fields;
  return records.next(fields) && records.next(fields);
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

namespace {

std::optional<std::pair<double, double>> time_span_of(std::istream& in, const fs::path& file) {
  CsvReader records(in, file);
  std::vector<std::string> fields;
  if (!records.next(fields)) return std::nullopt;  // the header
  std::optional<std::string> first, last;
  while (records.next(fields)) {
    if (!first) first = fields.front();
    last = std::move(fields.front());
  }
  if (!first) return std::nullopt;
  const auto t0 = to_number(*first), t1 = to_number(*last);
  if (!t0 || !t1) return std::nullopt;
  return std::make_pair(*t0, *t1);
}

}  // namespace

std::optional<std::pair<double, double>> time_span(const fs::path& file) {
  std::ifstream in = open_text(file);
  return time_span_of(in, file);
}

std::optional<std::pair<double, double>> time_span_of_text(const std::string& csv, const fs::path& file) {
  std::istringstream in(csv);
  return time_span_of(in, file);
}

void downsample_csv(const fs::path& from, const fs::path& to, size_t every) {
  write_file_atomically(to, downsampled_csv(from, every));
}

std::string downsampled_csv(const fs::path& from, size_t every) {
  std::ifstream in = open_text(from);
  CsvReader records(in, from);
  std::vector<std::string> fields;
  std::string out, record, last;
  if (!records.next(fields, &record)) throw PlotInputError(fmt::format("{}: empty file, expected a header", from.string()));
  out += record + '\n';
  size_t row = 0;
  bool last_written = false;
  while (records.next(fields, &record)) {
    last_written = row % every == 0;
    if (last_written) out += record + '\n';
    last = std::move(record);
    ++row;
  }
  if (!last_written && row > 0) out += last + '\n';
  return out;
}

}  // namespace sgfpt::plot
