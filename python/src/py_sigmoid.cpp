// sgfpt.sigmoid and sgfpt.fixed_point: a sigmoid generator F (docs/model.md §4) and its fixed
// points (paper Fig. 1), evaluated by the same code the controller runs.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "py_common.hpp"
#include <sgfpt/io/descriptor.hpp>
#include <sgfpt/io/resolved.hpp>
#include <sgfpt/sigmoid/fixed_point.hpp>

namespace sgfpt::python {
namespace {

// Converted (copied when strided, reversed or of another dtype) to contiguous doubles.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A sigmoid and what the resolved descriptor says of it.
struct PySigmoid {
  SigmoidConfig config;
  Sigmoid F;
  std::string resolved;  // its object in the resolved descriptor (JSON text)

  static PySigmoid load(const Source& s) {
    const ExperimentConfig c =
        s.is_path ? io::load_descriptor_fragment(std::filesystem::path(s.text), kPointer, "sigmoid")
                  : io::load_descriptor_fragment(s.json("sigmoid"), s.base(), kPointer, "sigmoid (JSON text)");
    const SigmoidConfig& sc = c.controller.adaptation.sigmoid;
    return PySigmoid{sc, Sigmoid(sc), io::to_json(c)["controller"]["adaptation"]["sigmoid"].dump()};
  }

  // f(x) elementwise over any array shape (a Python float gives a 0-d array).
  template <class Fn>
  static py::array_t<double> map(const Array& x, Fn f) {
    py::array_t<double> y(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
    const auto n = x.size();
    const double* in = x.data();
    double* out = y.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) out[i] = f(in[i]);
    return y;
  }

  static constexpr const char* kPointer = "/controller/adaptation/sigmoid";
};

py::tuple as_tuple(const FixedPoint& p) { return py::make_tuple(p.x, p.slope, p.contractive()); }

}  // namespace

void bind_sigmoid(py::module_& m) {
  py::class_<PySigmoid>(m, "Sigmoid")
      .def(py::init(&PySigmoid::load), py::arg("source"))
      .def_property_readonly("kind", [](const PySigmoid& s) { return s.config.kind; })
      .def_property_readonly("resolved", [](const PySigmoid& s) { return s.resolved; })
      .def("value", [](const PySigmoid& s, const Array& x) {
        return PySigmoid::map(x, [&](double v) {
          bool in_domain = true;
          const double y = s.F(v, in_domain);
          return in_domain ? y : std::numeric_limits<double>::quiet_NaN();
        });
      })
      .def("derivative", [](const PySigmoid& s, const Array& x) {
        return PySigmoid::map(x, [&](double v) {
          bool in_domain = true;
          (void)s.F(v, in_domain);
          return in_domain ? s.F.derivative(v) : std::numeric_limits<double>::quiet_NaN();
        });
      })
      .def("in_domain", [](const PySigmoid& s, const Array& x) {
        return PySigmoid::map(x, [&](double v) {
          bool in_domain = true;
          (void)s.F(v, in_domain);
          return in_domain ? 1.0 : 0.0;
        });
      })
      .def_property_readonly("scan_range", [](const PySigmoid& s) {
        double lo = 0.0, hi = 0.0;
        fixed_point_scan_range(s.config, lo, hi);
        return py::make_tuple(lo, hi);
      })
      .def("fixed_points", [](const PySigmoid& s) {
        double lo = 0.0, hi = 0.0;
        fixed_point_scan_range(s.config, lo, hi);
        py::list out;
        for (const FixedPoint& p : fixed_points(s.F, lo, hi)) out.append(as_tuple(p));
        return out;
      })
      .def("contractive_fixed_point", [](const PySigmoid& s) -> py::object {
        const std::optional<FixedPoint> p = contractive_fixed_point(s.F);
        return p ? py::object(as_tuple(*p)) : py::object(py::none());
      });
}

}  // namespace sgfpt::python
