#include "reference_problem.hpp"

#include <cmath>

#include "nearest_name.hpp"

namespace stepwise {

void ReferenceProblem::exact_solution(double, std::span<double>) const {
  throw std::logic_error(name() + " has no exact solution");
}

std::vector<std::string> ReferenceProblem::component_names() const {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < dimension(); ++i) names.push_back("y" + std::to_string(i));
  return names;
}

void ReferenceProblem::declare(std::string name, double* slot, std::string unit,
                               std::string description) {
  parameters_.push_back({std::move(name), slot, std::move(unit), std::move(description)});
}

double ReferenceProblem::parameter(std::string_view name) const {
  for (const ProblemParameter& p : parameters_)
    if (p.name == name) return *p.value;
  throw std::invalid_argument(this->name() + " has no parameter '" + std::string(name) + "'");
}

void ReferenceProblem::set_parameter(std::string_view name, double value) {
  for (const ProblemParameter& p : parameters_) {
    if (p.name != name) continue;
    if (!std::isfinite(value))
      throw std::invalid_argument(this->name() + ": parameter " + p.name + " must be finite");
    const double old = *p.value;
    *p.value = value;
    try {
      check_parameters();
    } catch (...) {
      *p.value = old;
      throw;
    }
    return;
  }
  std::vector<std::string> known;
  for (const ProblemParameter& p : parameters_) known.push_back(p.name);
  std::string message = this->name() + " has no parameter '" + std::string(name) + "'";
  const std::string near = nearest_name(name, known);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  if (!known.empty()) {
    message += "; its parameters are";
    for (const std::string& k : known) message += " " + k;
  }
  throw std::invalid_argument(message);
}

}  // namespace stepwise
