#pragma once
// A system written in Python: f(t, y) returns y' (anything NumPy reads as n
// numbers), optionally jac(t, y) the n x n Jacobian; without it, implicit
// methods get forward differences (difference_jacobian.hpp).  Each call takes
// the GIL; y is passed as a read-only NumPy view of the method's state.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>

#include "integrators/ode_system.hpp"
#include "systems/difference_jacobian.hpp"

namespace stepwise::python {

class PythonSystem final : public OdeSystem {
 public:
  PythonSystem(pybind11::object f, pybind11::object jac, std::size_t n);
  std::string name() const override { return "python function"; }
  std::size_t dimension() const override { return n_; }
  bool has_jacobian() const override { return true; }
  bool has_analytic_jacobian() const { return !jac_.is_none(); }

 protected:
  void evaluate_derivative(double t, std::span<const double> y,
                           std::span<double> dydt) const override;
  void evaluate_jacobian(double t, std::span<const double> y, std::span<double> J) const override;

 private:
  pybind11::object f_, jac_;
  std::size_t n_;
  mutable DifferenceJacobian difference_;
};

}  // namespace stepwise::python
