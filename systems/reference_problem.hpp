#pragma once
// A reference problem: an ODE system with its initial values, a default
// interval [0, T], settable parameters, and what its results are measured
// against: the exact solution y(t), or a published reference value at T.

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../integrators/ode_system.hpp"

namespace stepwise {

struct ProblemParameter {
  std::string name;
  double* value;  // the problem's own member
  std::string unit;
  std::string description;
};

class ReferenceProblem : public OdeSystem {
 public:
  ReferenceProblem() = default;
  ReferenceProblem(const ReferenceProblem&) = delete;  // parameters point into *this
  ReferenceProblem& operator=(const ReferenceProblem&) = delete;

  virtual std::string description() const = 0;
  virtual bool stiff() const { return false; }
  virtual double default_end_time() const = 0;
  virtual void initial_state(std::span<double> y0) const = 0;

  // The exact y(t), where the problem has one.
  virtual bool has_exact_solution() const { return true; }
  virtual void exact_solution(double t, std::span<double> y) const;
  // A published reference y(T) at the default end time, for problems without
  // an exact solution (the source is cited where it is defined).
  virtual std::optional<std::vector<double>> reference_at_end() const { return std::nullopt; }
  // The first components the significant correct digits are taken over, as
  // the problem's source takes them (all of them, unless it says otherwise).
  virtual std::size_t digits_components() const { return dimension(); }

  // Where a state leaves what the problem's solution keeps (concentrations
  // that are never negative, a conserved sum): what is wrong, or "" if nothing.
  // A solve that ends there is a result to doubt, and says so.
  virtual std::string domain_violation(std::span<const double> /*y*/) const { return ""; }

  // The names of y's components, for tables ("y0", "y1", ... unless named).
  virtual std::vector<std::string> component_names() const;

  // Quantities the exact solution keeps (an energy), by name; a solve
  // reports how far the method let them drift.
  virtual std::vector<std::string> invariant_names() const { return {}; }
  virtual void invariants(double /*t*/, std::span<const double> /*y*/,
                          std::span<double> /*values*/) const {}

  const std::vector<ProblemParameter>& parameters() const { return parameters_; }
  double parameter(std::string_view name) const;
  // Throws std::invalid_argument naming the parameter (and the nearest known
  // name) or saying why the value is not allowed.
  void set_parameter(std::string_view name, double value);

 protected:
  void declare(std::string name, double* slot, std::string unit, std::string description);
  // Throws std::invalid_argument when the parameters make no sense together.
  virtual void check_parameters() const {}

 private:
  std::vector<ProblemParameter> parameters_;
};

}  // namespace stepwise
