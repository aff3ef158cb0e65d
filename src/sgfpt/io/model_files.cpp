// The files a model reads (model_files.hpp).
#include <sgfpt/io/model_files.hpp>

#include <functional>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/printable.hpp>

namespace sgfpt::io {
using namespace sgfpt::fuzzy_io;  // the layer below

namespace {

// One file's load: its text, then the system or the error, set once by the first caller.
struct Load {
  std::string path;
  std::size_t hash = 0;
  std::string text;  // compared in full on a hit: equal hashes never alias two contents
  std::mutex mutex;  // held while loading
  bool done = false;
  std::shared_ptr<const FuzzySystem> system;
  std::string error;  // a FuzzyFileError's message
};

// The most recently used loads first; at most kMaxEntries, and at most kMaxBytes of text
// besides the newest. A dropped load lives on in the systems the runs still hold.
class LoadCache {
 public:
  std::shared_ptr<Load> find_or_add(const std::string& path, std::string&& text) {
    const std::size_t hash = std::hash<std::string_view>{}(text);
    const std::lock_guard<std::mutex> guard(mutex_);
    for (auto it = loads_.begin(); it != loads_.end(); ++it) {
      if ((*it)->path != path || (*it)->hash != hash || (*it)->text != text) continue;
      loads_.splice(loads_.begin(), loads_, it);
      return loads_.front();
    }
    auto load = std::make_shared<Load>();
    load->path = path;
    load->hash = hash;
    load->text = std::move(text);
    loads_.push_front(load);
    std::size_t bytes = 0;
    for (auto it = loads_.begin(); it != loads_.end();) {
      const bool keep = it == loads_.begin() ||
                        (static_cast<std::size_t>(std::distance(loads_.begin(), it)) < kMaxEntries &&
                         bytes + (*it)->text.size() <= kMaxBytes);
      if (keep) {
        if (it != loads_.begin()) bytes += (*it)->text.size();
        ++it;
      } else {
        it = loads_.erase(it);
      }
    }
    return load;
  }

 private:
  static constexpr std::size_t kMaxEntries = 8;
  static constexpr std::size_t kMaxBytes = std::size_t{64} << 20;
  std::mutex mutex_;
  std::list<std::shared_ptr<Load>> loads_;
};

LoadCache& cache() {
  static LoadCache c;
  return c;
}

}  // namespace

void fuzzy_file_work(const std::function<void(const std::atomic<bool>* stop)>& work) {
  try {
    work(interrupt_flag());
  } catch (const FuzzyLoadStopped& e) {
    const std::string what = printable(e.what());
    throw_if_interrupted(what);
    throw Interrupted(interrupt_signal(), what);  // the flag was cleared meanwhile
  } catch (const FuzzyFileError& e) {
    throw FuzzyFileError(printable(e.what()));
  }
}

FuzzyFileText read_fuzzy_file(const std::filesystem::path& file) {
  const std::optional<FuzzyFormat> format = fuzzy_format_of(file);
  if (!format) {
    throw FuzzyFileError(printable(fmt::format(
        "'{}': expected a fuzzylite .fll or a MATLAB .fis file", file.string())));
  }
  try {
    return {read_input_file(file, "fuzzy system"), *format};
  } catch (const DescriptorError& e) {
    throw FuzzyFileError(printable(e.issues().front().message));
  }
}

std::shared_ptr<const FuzzySystem> load_fuzzy_system(const std::filesystem::path& file) {
  FuzzyFileText f = read_fuzzy_file(file);
  const std::shared_ptr<Load> load = cache().find_or_add(file.string(), std::move(f.text));
  const std::lock_guard<std::mutex> guard(load->mutex);
  if (!load->done) {
    try {
      fuzzy_file_work([&](const std::atomic<bool>* stop) {
        load->system = fuzzy_system_from_text(load->text, f.format, file.string(), stop);
      });
    } catch (const FuzzyFileError& e) {
      load->error = e.what();  // the same content gives the same error
    }
    load->done = true;  // not reached when interrupted: the next call loads again
  }
  if (!load->system) throw FuzzyFileError(load->error);
  return load->system;
}

std::vector<DatasetRow> read_fuzzy_dataset(const std::filesystem::path& file) {
  if (file.extension() == ".gz")  // Debian ships its datasets plain: no zlib for this
    throw FuzzyFileError(printable(fmt::format(
        "dataset '{}' is gzipped; decompress it first (gunzip -k)", file.string())));
  try {
    return parse_dataset(read_input_file(file, "fuzzylite dataset"), file.string());
  } catch (const DescriptorError& e) {
    throw FuzzyFileError(printable(e.issues().front().message));
  } catch (const FuzzyFileError& e) {
    throw FuzzyFileError(printable(e.what()));
  }
}

ModelConfig load_model_file(const std::filesystem::path& file) {
  return load_descriptor_fragment(file, "/controller/model", "model").controller.model;
}

}  // namespace sgfpt::io
