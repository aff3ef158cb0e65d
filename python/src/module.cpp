// The extension module sgfpt._sgfpt (docs/python.md): the C++ core in process. The public API
// and its docstrings are sgfpt/__init__.py's; this module is what it calls.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <set>
#include <thread>

#include <pybind11/stl.h>

#include "py_common.hpp"
#include <sgfpt/accuracy/accuracy.hpp>
#include <sgfpt/io/descriptor_error.hpp>
#include <sgfpt/io/input_file.hpp>
#include <sgfpt/io/interrupt.hpp>
#include <sgfpt/io/io_error.hpp>
#include <sgfpt/io/output_dir.hpp>
#include <sgfpt/io/provenance.hpp>
#include <sgfpt/io/work_limit.hpp>
#include <sgfpt/plot/plot_gnuplot.hpp>
#include <sgfpt/suite/suite_runner.hpp>

namespace sgfpt::python {
namespace fs = std::filesystem;

fs::path Source::base() const {
  return is_path ? fs::absolute(fs::path(text)).parent_path() : fs::current_path();
}

nlohmann::json Source::json(const std::string& what) const {
  if (is_path) return io::read_json_file(fs::path(text), what);
  return io::parse_json_text(text, what + " (JSON text)");
}

namespace {

// Each call has a stop of its own (io::StopScope on its worker thread, which the suite's OpenMP
// threads take over): a Ctrl-C stops the calls in flight, and a call started after it runs.
std::mutex g_calls_mutex;
std::set<io::Stop*> g_calls;

struct CallInFlight {
  io::Stop stop;
  CallInFlight() {
    const std::lock_guard lock(g_calls_mutex);
    g_calls.insert(&stop);
  }
  ~CallInFlight() {
    const std::lock_guard lock(g_calls_mutex);
    g_calls.erase(&stop);
  }
  CallInFlight(const CallInFlight&) = delete;
  CallInFlight& operator=(const CallInFlight&) = delete;
};

void stop_calls_in_flight() {
  const std::lock_guard lock(g_calls_mutex);
  for (io::Stop* stop : g_calls) stop->request(SIGINT);
}

// The pending KeyboardInterrupt replaced by one that says where the work stopped.
void raise_keyboard_interrupt(const std::string& message) {
  if (PyErr_Occurred() && !PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) throw py::error_already_set();
  PyErr_Clear();
  PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
  throw py::error_already_set();
}

py::object error_class(const char* name) { return py::module_::import("sgfpt._errors").attr(name); }

void set_error(const char* name, const std::string& message) {
  PyErr_SetObject(error_class(name).ptr(), py::str(message).ptr());
}

}  // namespace

namespace {
std::mutex g_limit_mutex;
int g_unlimited = 0;  // calls in flight that lifted the work limit
}  // namespace

WorkLimit::WorkLimit(bool enforce) : enforce_(enforce) {
  std::lock_guard lock(g_limit_mutex);
  if (!enforce_) ++g_unlimited;
  io::set_work_limit(g_unlimited == 0);
}

WorkLimit::~WorkLimit() {
  std::lock_guard lock(g_limit_mutex);
  if (!enforce_) --g_unlimited;
  io::set_work_limit(g_unlimited == 0);
}

void call_interruptibly(const std::function<void()>& work) {
  CallInFlight call;
  std::packaged_task<void()> task([&] {
    const io::StopScope scope(&call.stop);
    work();
  });
  std::future<void> done = task.get_future();
  std::thread worker(std::move(task));
  bool signalled = false;
  for (;;) {
    std::future_status state;
    {
      py::gil_scoped_release unlocked;
      state = done.wait_for(std::chrono::milliseconds(50));
    }
    if (state == std::future_status::ready) break;
    if (PyErr_CheckSignals() != 0) {  // only the main thread runs handlers; elsewhere it is 0
      signalled = true;
      stop_calls_in_flight();
      break;
    }
  }
  {
    py::gil_scoped_release unlocked;
    worker.join();
  }
  if (!signalled) {
    try {
      done.get();
    } catch (const io::Interrupted& e) {  // another call's stop
      raise_keyboard_interrupt(e.what());
    }
    return;
  }
  std::string message = "interrupted by SIGINT";
  try {
    done.get();
  } catch (const io::Interrupted& e) {
    message = e.what();
  } catch (...) {  // the work's own failure comes second to the interrupt
  }
  raise_keyboard_interrupt(message);
}

void register_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::DescriptorError& e) {
      // The pointers as the CLI prints them (main.cpp): the root as "/".
      py::list errors;
      std::string message;
      for (const io::Issue& i : e.issues()) {
        const std::string pointer = i.pointer.empty() ? "/" : i.pointer;
        errors.append(py::make_tuple(pointer, i.message));
        message += (message.empty() ? "" : "\n") + pointer + ": " + i.message;
      }
      py::object error = error_class("DescriptorError")(message, errors);
      PyErr_SetObject(error_class("DescriptorError").ptr(), error.ptr());
    } catch (const io::OutputRefused& e) {
      set_error("OutputRefused", e.what());
    } catch (const suite::SuiteUsageError& e) {
      set_error("UsageError", e.what());
    } catch (const accuracy::ReferenceFailed& e) {
      set_error("ReferenceFailed", e.what());
    } catch (const io::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const io::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const plot::PlotInputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {  // e.g. a removed current directory
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

}  // namespace sgfpt::python

PYBIND11_MODULE(_sgfpt, m) {
  namespace sp = sgfpt::python;
  m.doc() = "sgfpt's C++ core (use the sgfpt package, not this module)";
  m.attr("__version__") = sgfpt::io::version();
  sp::register_errors(m);
  sp::bind_run(m);
  sp::bind_suite(m);
  sp::bind_sigmoid(m);
  sp::bind_tune(m);
  m.def("provenance", [] { return sgfpt::io::provenance().dump(); },
        "The provenance of results made in this process (JSON text).");
  m.def("set_command_line", [](std::vector<std::string> argv) {
    std::vector<char*> ptrs;  // set_command_line copies the strings
    for (std::string& a : argv) ptrs.push_back(a.data());
    sgfpt::io::set_command_line(static_cast<int>(ptrs.size()), ptrs.data());
  });
}
