// NpySeriesWriter: a run's series as a NumPy .npy file (format version 1.0) and its sidecar
// (docs/model.md §10).
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include <sgfpt/io/run_writer.hpp>

namespace sgfpt::io {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
constexpr std::size_t kPreamble = 10;  // magic (6), version (2), header length (2)
constexpr std::uint64_t kWidestCount = std::numeric_limits<std::uint64_t>::max();  // 20 digits

// The header dict NumPy writes for a C-order float64 matrix (numpy.lib.format).
std::string header_dict(std::uint64_t rows, std::size_t columns) {
  return fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}", rows, columns);
}

// The preamble, the dict and its padding: `bytes` long, '\n' last, so the data starts 64-byte
// aligned (NumPy's own rule). The padding left for a 20-digit count lets the header be rewritten
// in place with the final count, as numpy.lib.format does for growable files.
std::string npy_header(std::uint64_t rows, std::size_t columns, std::size_t bytes) {
  std::string h = "\x93NUMPY";
  h += '\x01';
  h += '\x00';
  const std::size_t len = bytes - kPreamble;
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>(len >> 8);
  h += header_dict(rows, columns);
  h.resize(bytes - 1, ' ');
  h += '\n';
  return h;
}

std::size_t header_size(std::size_t columns) {
  const std::size_t widest = kPreamble + header_dict(kWidestCount, columns).size() + 1;
  return (widest + 63) / 64 * 64;
}

}  // namespace

std::size_t NpySeriesWriter::header_bytes(std::size_t columns) { return header_size(columns); }

NpySeriesWriter::NpySeriesWriter(const fs::path& file, const std::vector<std::string>& header)
    : path_(file),
      columns_(header),
      header_bytes_(header_size(header.size())),
      block_(std::max(kBlockBytes / sizeof(double), header.size())) {
  if (header_bytes_ - kPreamble > 0xffff)  // version 1.0's length field is 16 bits
    throw IoError(fmt::format("cannot write {}: {} columns do not fit a .npy 1.0 header", file.string(),
                              header.size()));
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw IoError(fmt::format("cannot create {}: {}", file.string(), std::strerror(errno)));
  std::setvbuf(f_, nullptr, _IONBF, 0);  // the blocks are large already: no second copy
  const std::string h = npy_header(0, columns_.size(), header_bytes_);
  if (std::fwrite(h.data(), 1, h.size(), f_) != h.size()) {
    const int err = errno;
    std::fclose(f_);  // the destructor does not run for a constructor that throws
    f_ = nullptr;
    throw IoError(detail::write_failure(path_, err, std::nan("")));
  }
}

NpySeriesWriter::~NpySeriesWriter() {
  if (f_) std::fclose(f_);
}

void NpySeriesWriter::fail(int err) {
  if (!failed_) errno_ = err;
  failed_ = true;
}

void NpySeriesWriter::flush_block(double t) {
  if (used_ == 0) return;
  if constexpr (std::endian::native == std::endian::big) {  // the file says '<f8'
    for (std::size_t i = 0; i < used_; ++i) {
      std::uint64_t u = std::bit_cast<std::uint64_t>(block_[i]);
      u = __builtin_bswap64(u);
      block_[i] = std::bit_cast<double>(u);
    }
  }
  const std::size_t n = used_;
  used_ = 0;
  if (std::fwrite(block_.data(), sizeof(double), n, f_) == n) return;
  fail(errno);
  throw IoError(detail::write_failure(path_, errno_, t));
}

void NpySeriesWriter::row(const Row& r) {
  if (failed_) throw IoError(fmt::format("cannot write {}: a row after a failed write", path_.string()));
  const std::size_t width = 1 + r.values.size();
  if (width != columns_.size()) {  // a row of another width would shift every later one
    failed_ = true;
    throw IoError(fmt::format("cannot write {}: a row of {} values, the header has {} columns", path_.string(),
                              width, columns_.size()));
  }
  if (used_ + width > block_.size()) flush_block(r.t);
  double* p = block_.data() + used_;
  *p = r.t;
  std::memcpy(p + 1, r.values.data(), r.values.size() * sizeof(double));
  used_ += width;
  ++rows_;
}

void NpySeriesWriter::close() {
  if (!f_) return;
  if (failed_) throw IoError(fmt::format("cannot write {}: closed after a failed write", path_.string()));
  flush_block(std::nan(""));
  if (!failed_) {
    const std::string h = npy_header(rows_, columns_.size(), header_bytes_);
    if (std::fseek(f_, 0, SEEK_SET) != 0 || std::fwrite(h.data(), 1, h.size(), f_) != h.size()) fail(errno);
  }
  if (std::fflush(f_) != 0 || std::ferror(f_)) fail(errno);
  if (std::fclose(f_) != 0) fail(errno);
  f_ = nullptr;
  if (failed_) throw IoError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno_)));
  const nlohmann::json sidecar = {{"file", path_.filename().string()}, {"columns", columns_}, {"rows", rows_}};
  write_file_atomically(fs::path(path_).replace_extension(".json"), sidecar.dump(2) + "\n");
}

}  // namespace sgfpt::io
