// What the binding files share: how a descriptor arrives from Python, how long C++ work runs
// with the GIL released and stops for Ctrl-C, and how C++ errors become Python exceptions.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace sgfpt::python {
namespace py = pybind11;

/// A descriptor (experiment, suite, study, sigmoid) as the Python layer passes it: the path of
/// a file, or JSON text (a dict is dumped by Python first). Inline JSON reads its relative
/// paths (fuzzy files, a suite's descriptors) from the current directory.
struct Source {
  bool is_path = false;
  std::string text;  ///< the path, or the JSON text
  std::filesystem::path base() const;  ///< where relative paths inside it are read from
  nlohmann::json json(const std::string& what) const;  ///< the parsed text (strict, as files are)
};

/// Runs `work` on a thread of its own with the GIL released, under a stop of its own
/// (io::StopScope). The calling thread wakes every 50 ms, takes the GIL and runs Python's signal
/// handlers (PyErr_CheckSignals; only on the main thread); when they raise (Ctrl-C:
/// KeyboardInterrupt), the stop of every call in flight is requested, the work stops at its next
/// control cycle the way a signal stops the CLI (temporary directories removed, a suite
/// resumable), and the exception is raised, carrying the work's own message; the other calls
/// raise KeyboardInterrupt too. A call started afterwards has a fresh stop and runs. No signal
/// handler is installed.
void call_interruptibly(const std::function<void()>& work);

/// The work limit (io::set_work_limit) for the length of one call: lifted while any call that
/// passed work_limit=False is in flight, enforced otherwise.
class WorkLimit {
 public:
  explicit WorkLimit(bool enforce);
  ~WorkLimit();
  WorkLimit(const WorkLimit&) = delete;
  WorkLimit& operator=(const WorkLimit&) = delete;

 private:
  bool enforce_;
};

/// The Python exception classes of sgfpt/_errors.py and the translation of the C++ ones.
void register_errors(py::module_& m);

/// @{
/// The parts of the module, one file each.
void bind_run(py::module_& m);
void bind_suite(py::module_& m);
void bind_sigmoid(py::module_& m);
void bind_tune(py::module_& m);
/// @}

}  // namespace sgfpt::python
