#include "step_limit.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "request.hpp"
#include "integrators/registry.hpp"
#include "stiffest_modes.hpp"
#include "systems/damped_oscillator.hpp"

namespace stepwise {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Largest h in (0, h_max] from 0 up to which stable(h) holds, bisected to a
// relative `precision`; 0 if unstable at the smallest probe, h_max if never.
template <class Stable>
double largest_stable(Stable stable, double h_start, double h_max, double precision) {
  double lo = 0.0, hi = inf;
  double h = h_start;
  if (stable(h)) {
    lo = h;
    while (lo < h_max) {
      h = std::min(2.0 * lo, h_max);
      if (!stable(h)) {
        hi = h;
        break;
      }
      lo = h;
    }
    if (hi == inf) return lo;
  } else {
    hi = h;
    while (hi > h_start * 1e-6) {
      h = 0.5 * hi;
      if (stable(h)) {
        lo = h;
        break;
      }
      hi = h;
    }
    if (lo == 0.0) return 0.0;
  }
  while (hi - lo > precision * hi) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

// The first loss of stability scanning dt upward: from a stable step
// (h_start, halved until stable, not below h_min) in factors of 1.1 up to
// h_max, then bisected to a relative `precision`.  Where stability is not
// monotonic in dt (contacts), this is the first limit a user raising dt meets.
template <class Stable>
double first_unstable(Stable stable, double h_start, double h_max, double precision,
                      double h_min) {
  double lo = h_start;
  while (!stable(lo)) {
    if (lo <= h_min) return 0.0;
    lo = std::max(0.5 * lo, h_min);
  }
  double hi = lo;
  for (;;) {
    if (lo >= h_max) return h_max;
    hi = std::min(1.1 * lo, h_max);
    if (!stable(hi)) break;
    lo = hi;
  }
  while (hi - lo > precision * hi) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

double modal_spectral_radius(const std::string& method_name, double omega, double zeta, double h) {
  DampedOscillator mode;
  mode.set_parameter("k", omega * omega);
  mode.set_parameter("c", 2.0 * zeta * omega);
  auto method = make_method(method_name);
  SolveOptions options;
  options.dt = h;
  options.divergence_factor = inf;
  // The step is linear on this linear system: its matrix column by column
  Eigen::Matrix2d S;
  for (int j = 0; j < 2; ++j) {
    std::vector<double> y{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0};
    const SolveResult run = method->integrate(mode, 0.0, h, y, options);
    if (run.status != SolveStatus::ok) return inf;
    S(0, j) = y[0];
    S(1, j) = y[1];
  }
  return Eigen::EigenSolver<Eigen::Matrix2d>(S, false).eigenvalues().cwiseAbs().maxCoeff();
}

double predicted_step_limit(const std::string& method, std::complex<double> lambda) {
  const double magnitude = std::abs(lambda);
  if (magnitude == 0.0) return inf;
  // A mode that grows by itself (Re lambda > 0) is the physics', not the method's
  if (lambda.real() > 1e-9 * magnitude) return inf;
  // An oscillating mode: x'' = -w^2 x - 2 z w x' with w = |lambda|; a real one,
  // the fast root of an overdamped pair: x'' = lambda x' (stiffness ~ 0)
  const bool real = std::abs(lambda.imag()) <= 1e-9 * magnitude;
  const double omega = real ? 1e-6 * magnitude : magnitude;
  const double zeta = real ? magnitude / (2.0 * omega) : std::clamp(-lambda.real() / omega, 0.0, 1.0);
  // rho <= 1 up to round-off
  const auto stable = [&](double h) {
    return modal_spectral_radius(method, omega, zeta, h) <= 1.0 + 1e-12;
  };
  const double h = largest_stable(stable, 1e-3 / magnitude, 1e3 / magnitude, 1e-6);
  // Stable only for |lambda| h < 1e-4 means stable only within round-off: none
  return h < 1e-4 / magnitude ? 0.0 : h >= 1e3 / magnitude ? inf : h;
}

std::string instability(const particles::ParticleSystem& system, std::span<const double> y0,
                        const std::string& method, double dt, double until,
                        const std::map<std::string, std::string>& settings) {
  const double E0 = system.energy(y0).total();
  const double ceiling = E0 + 10.0 * std::max(1e-9, system.energy_scale(y0));
  SolveOptions options;
  options.dt = dt;
  options.settings = settings;
  options.largest_magnitude = system.largest_finite_magnitude();
  options.output_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(until / dt / 1000));
  double highest = E0;
  std::vector<double> y(y0.begin(), y0.end());
  const SolveResult run = make_method(method)->integrate(
      system, 0.0, until, y, options,
      [&](double, std::span<const double> state) { highest = std::max(highest, system.energy(state).total()); });
  if (run.status == SolveStatus::diverged) return "diverged";
  if (run.status == SolveStatus::failed) return "failed: " + run.message;
  if (!(highest <= ceiling)) return "energy grew";
  return "";
}

StepLimitResult run_step_limit(const particles::ParticleSystem& system, std::span<const double> y0,
                               const std::string& scene_name, const StepLimitSettings& settings) {
  if (settings.methods.empty()) throw UsageError("give at least one method with {method}");
  require_positive("until", settings.until);
  for (const std::string& name : settings.methods) {
    const MethodEntry& entry = method_by_name(name);
    if (!entry.info.takes_dt())
      throw UsageError("method '" + name +
                       "' is adaptive: it chooses its own steps, so it has no step limit to measure");
  }
  StepLimitResult result;
  result.scene = scene_name;
  result.until = settings.until;
  const StiffestModes modes = stiffest_modes(system, 0.0, y0);
  if (modes.eigenvalues.empty())
    throw std::runtime_error("the stiffest modes of " + scene_name + " did not converge");
  result.modes = modes.eigenvalues;
  result.modes_converged = modes.converged;
  const double omega_max = std::abs(result.modes.front());
  const double dt_low = settings.until / 1e5, dt_high = settings.until / 10;

  for (const std::string& name : settings.methods) {
    StepLimit limit{name, inf, 0.0, "", result.modes.front()};
    for (const std::complex<double>& lambda : result.modes) {
      const double h = predicted_step_limit(name, lambda);
      if (h < limit.predicted_dt) {
        limit.predicted_dt = h;
        limit.limiting_eigenvalue = lambda;
      }
    }
    // Measure by runs over the horizon, from the prediction where there is one
    double unstable_dt = inf;  // the smallest unstable step tried, and why it was
    const auto stable = [&](double dt) {
      const std::string why = instability(system, y0, name, dt, settings.until);
      if (!why.empty() && dt < unstable_dt) {
        unstable_dt = dt;
        limit.unstable_by = why;
      }
      return why.empty();
    };
    const double start = limit.predicted_dt > 0.0 && std::isfinite(limit.predicted_dt)
                             ? std::clamp(limit.predicted_dt, dt_low, dt_high)
                             : std::clamp(0.1 / omega_max, dt_low, dt_high);
    const double found = first_unstable(stable, start, dt_high, 1e-2, dt_low);
    limit.measured_dt = found >= dt_high ? inf : found;
    result.limits.push_back(limit);
  }
  return result;
}

void write_step_limit(const StepLimitResult& result, const StepLimitSettings& settings,
                      OutputFolder& folder) {
  std::ostream& out = folder.open("step_limit.csv");
  out << "method,predicted_dt,measured_dt,unstable_by,stiffest_eigenvalue,eigenvalue_re,eigenvalue_im\n";
  Provenance provenance{"step_limit", command_line(), {}, {}};
  std::string methods;
  for (const StepLimit& l : result.limits) {
    out << l.method << ',' << l.predicted_dt << ',' << l.measured_dt << ",\"" << l.unstable_by
        << "\"," << std::abs(l.limiting_eigenvalue) << ',' << l.limiting_eigenvalue.real() << ','
        << l.limiting_eigenvalue.imag() << '\n';
    provenance.results[l.method + ".predicted_dt"] = std::to_string(l.predicted_dt);
    provenance.results[l.method + ".measured_dt"] = std::to_string(l.measured_dt);
    methods += (methods.empty() ? "" : ",") + l.method;
  }
  provenance.parameters = {
      {"scene", result.scene},
      {"methods", methods},
      {"horizon", std::to_string(settings.until)},
      {"criterion", "a run over [0, horizon] at dt is stable when it neither diverges nor "
                    "fails and its total energy stays below E(0) + 10 S(0), S(0) the energy the "
                    "scene has to exchange (its energies' magnitudes plus M |g| L)"},
      {"modes_converged", result.modes_converged ? "true" : "false"},
      {"stiffest_abs_eigenvalue", std::to_string(std::abs(result.modes.front()))}};
  write_provenance(folder, provenance);
}

}  // namespace stepwise
