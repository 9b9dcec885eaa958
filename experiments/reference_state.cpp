#include "reference_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "integrators/registry.hpp"

namespace stepwise {

std::optional<ReferenceState> known_reference(const ReferenceProblem& problem, double T) {
  if (problem.has_exact_solution()) {
    ReferenceState r{std::vector<double>(problem.dimension()), "exact solution"};
    problem.exact_solution(T, r.y);
    return r;
  }
  if (T == problem.default_end_time())
    if (auto y = problem.reference_at_end()) return ReferenceState{*y, "published reference at T"};
  return std::nullopt;
}

std::vector<double> accurate_solve(const OdeSystem& system, std::span<const double> y0, double t,
                                   const std::string& method) {
  std::vector<double> y(y0.begin(), y0.end());
  SolveOptions options;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  if (method == "cvode:bdf" && system.has_sparse_jacobian() && system.dimension() > 64)
    options.settings["linear_solver"] = "klu";
  const SolveResult result = make_method(method)->integrate(system, 0.0, t, y, options);
  if (result.status != SolveStatus::ok)
    throw std::runtime_error("the reference solve (" + method + ") failed: " + result.message);
  return y;
}

ReferenceState solved_reference(const OdeSystem& system, std::span<const double> y0, double T) {
  ReferenceState r;
  r.y = accurate_solve(system, y0, T, "cvode:bdf");
  r.source = "reference solve (CVODE BDF at rtol 1e-12, checked by dopri5)";
  const std::vector<double> check = accurate_solve(system, y0, T, "dopri5");
  for (std::size_t i = 0; i < r.y.size(); ++i)
    r.error = std::max(r.error, std::abs(r.y[i] - check[i]));
  if (std::isnan(r.error)) r.error = std::numeric_limits<double>::infinity();
  return r;
}

}  // namespace stepwise
