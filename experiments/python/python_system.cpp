#include "python_system.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace stepwise::python {
namespace {

// y as a read-only array over the method's own memory (no copy)
py::array_t<double> view(std::span<const double> y) {
  py::array_t<double> array({py::ssize_t(y.size())}, {py::ssize_t(sizeof(double))}, y.data(),
                            py::none());
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

// What a Python function returned, as `count` doubles into `out`
void copy_result(const py::handle& value, std::span<double> out, const char* what,
                 std::size_t rows) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array) throw std::invalid_argument(std::string(what) + " must return numbers");
  if (std::size_t(array.size()) != out.size())
    throw std::invalid_argument(
        std::string(what) + " returned " + std::to_string(array.size()) + " numbers, not " +
        std::to_string(out.size()) +
        (rows > 1 ? " (" + std::to_string(rows) + " x " + std::to_string(rows) + ")"
                  : std::string()));
  std::copy(array.data(), array.data() + out.size(), out.begin());
}

}  // namespace

PythonSystem::PythonSystem(py::object f, py::object jac, std::size_t n)
    : f_(std::move(f)), jac_(std::move(jac)), n_(n), difference_(n) {
  if (!PyCallable_Check(f_.ptr())) throw std::invalid_argument("f must be callable as f(t, y)");
  if (!jac_.is_none() && !PyCallable_Check(jac_.ptr()))
    throw std::invalid_argument("jac must be callable as jac(t, y)");
  if (n_ == 0) throw std::invalid_argument("y0 must have at least one component");
}

void PythonSystem::evaluate_derivative(double t, std::span<const double> y,
                                       std::span<double> dydt) const {
  py::gil_scoped_acquire gil;
  copy_result(f_(t, view(y)), dydt, "f(t, y)", 1);
}

void PythonSystem::evaluate_jacobian(double t, std::span<const double> y,
                                     std::span<double> J) const {
  if (jac_.is_none()) return difference_(*this, t, y, J);
  py::gil_scoped_acquire gil;
  copy_result(jac_(t, view(y)), J, "jac(t, y)", n_);
}

}  // namespace stepwise::python
