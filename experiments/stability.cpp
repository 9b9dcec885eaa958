#include "stability.hpp"

#include <cmath>
#include <limits>

#include "../integrators/tableau/formula_methods.hpp"
#include "integrators/registry.hpp"
#include "request.hpp"
#include "step_limit.hpp"
#include "systems/dahlquist.hpp"
#include "systems/oscillator.hpp"

namespace stepwise {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Growth above 1 by more than round-off counts as unstable.
bool grows(double g) { return !(g <= 1.0 + 1e-12); }

// A method on y = [x; v] (symplectic Euler, Verlet) has no R(z); it is
// tested on the lecture's oscillator x'' = -omega^2 x, omega = k, instead
bool on_oscillator(const std::string& method_name) {
  return find_method(method_name).info.needs_second_order;
}

// x_n of `steps` steps of the method at k dt from x_0 = 1 (and v_0 = 0 on the oscillator).
StabilityTrajectory trajectory(const std::string& method_name, double k, double kdt, int steps) {
  Dahlquist dahlquist;
  dahlquist.set_parameter("k", k);
  Oscillator oscillator;
  oscillator.set_parameter("k", k * k);  // m = 1: omega = k
  const bool second_order = on_oscillator(method_name);
  const OdeSystem& problem = second_order ? static_cast<const OdeSystem&>(oscillator) : dahlquist;
  StabilityTrajectory path{method_name, kdt, {}, {}};
  std::vector<double> x = second_order ? std::vector<double>{1.0, 0.0} : std::vector<double>{1.0};
  SolveOptions options;
  options.dt = kdt / k;
  options.divergence_factor = inf;
  make_method(method_name)
      ->integrate(problem, 0.0, steps * *options.dt, x, options,
                  [&](double t, std::span<const double> y) {
                    path.t.push_back(t);
                    path.x.push_back(y[0]);
                  });
  return path;
}

}  // namespace

std::pair<int, int> growth_window(const MethodInfo& method, int steps) {
  const std::size_t k = formula_steps(method);
  return k == 1 ? std::pair{0, steps} : std::pair{int(100 * k), std::max(steps, 400)};
}

const char* test_equation(bool oscillator) { return oscillator ? "x'' = -k^2 x" : "x' = -k x"; }

double measured_amplification(const std::string& method_name, double k, double kdt, int steps) {
  // The spectral radius of its step on x'' = -k^2 x, measured column by column
  if (on_oscillator(method_name)) return modal_spectral_radius(method_name, k, 0.0, kdt / k);
  Dahlquist problem;
  problem.set_parameter("k", k);
  const double dt = kdt / k;
  std::vector<double> x{1.0};
  SolveOptions options;
  options.dt = dt;
  options.divergence_factor = inf;  // growth is the measurement here
  const auto [settle, measured] = growth_window(find_method(method_name).info, steps);
  double x_settled = 1.0;
  auto method = make_method(method_name);
  const SolveResult run =
      method->integrate(problem, 0.0, double(settle + measured) * dt, x, options,
                        [&, settle = settle](double t, std::span<const double> y) {
                          if (std::abs(t - double(settle) * dt) <= 1e-9 * dt * double(settle + 1))
                            x_settled = std::abs(y[0]);
                        });
  if (run.status != SolveStatus::ok) return inf;
  return std::pow(std::abs(x[0]) / x_settled, 1.0 / double(measured));
}

double stability_threshold(const std::function<double(double)>& growth, double search_limit) {
  // Probe outward from small k dt until the method grows
  double stable = 0.0, unstable = inf;
  for (double kdt = 0.05; kdt <= search_limit * (1 + 1e-12); kdt *= 1.1) {
    if (grows(growth(kdt))) {
      unstable = kdt;
      break;
    }
    stable = kdt;
  }
  if (unstable == inf) return inf;
  // Bisect the boundary; one below 1e-6 is taken for none (growth at every
  // step, as forward Euler's on the imaginary axis, just above round-off there)
  while (unstable - stable > 1e-7 * unstable) {
    if (unstable < 1e-6) return 0.0;
    const double mid = 0.5 * (stable + unstable);
    (grows(growth(mid)) ? unstable : stable) = mid;
  }
  return 0.5 * (stable + unstable);
}

StabilityResult run_stability(const StabilitySettings& settings) {
  require_positive("k", settings.k);
  require_positive("kdt_min", settings.kdt_min);
  require_positive("kdt_max", settings.kdt_max);
  if (settings.kdt_min > settings.kdt_max) throw UsageError("{kdt_min} must not exceed {kdt_max}");
  if (settings.points < 2) throw UsageError("{points} must be at least 2");
  if (settings.points > 100000) throw UsageError("{points} must be at most 100000");
  for (const double kdt : settings.trajectory_kdt) require_positive("trajectory_kdt", kdt);
  if (settings.methods.empty()) throw UsageError("give at least one method with {method}");

  StabilityResult result;
  for (const std::string& name : settings.methods) {
    const MethodEntry& entry = method_by_name(name);
    if (!entry.info.takes_dt())
      throw UsageError("method '" + name +
                       "' is adaptive: it has no fixed-step form, whose growth per step this "
                       "experiment measures");
    const auto& R = entry.info.stability_function;
    const double limit = entry.info.oscillator_limit;
    for (int i = 0; i < settings.points; ++i) {
      const double kdt =
          settings.kdt_min + (settings.kdt_max - settings.kdt_min) * i / (settings.points - 1);
      result.samples.push_back({name, kdt,
                                measured_amplification(name, settings.k, kdt, settings.steps),
                                R ? std::abs(R(-kdt)) : nan, on_oscillator(name)});
    }
    const double measured = stability_threshold(
        [&](double kdt) { return measured_amplification(name, settings.k, kdt, settings.steps); });
    const double theory = R ? stability_threshold([&](double kdt) { return std::abs(R(-kdt)); })
                          : limit > 0 ? limit
                                      : nan;
    result.thresholds.push_back({name, theory, measured, on_oscillator(name)});
    for (const double kdt : settings.trajectory_kdt)
      result.trajectories.push_back(trajectory(name, settings.k, kdt, settings.trajectory_steps));
  }
  return result;
}

void write_stability(const StabilityResult& result, const StabilitySettings& settings,
                     OutputFolder& folder) {
  std::ostream& samples = folder.open("stability.csv");
  samples << "method,k,dt,kdt,amplification,theory,stable,test_equation\n";
  for (const StabilitySample& s : result.samples)
    samples << s.method << ',' << settings.k << ',' << s.kdt / settings.k << ',' << s.kdt << ','
            << s.amplification << ',' << s.theory << ',' << (grows(s.amplification) ? 0 : 1) << ','
            << test_equation(s.oscillator) << '\n';

  std::ostream& paths = folder.open("trajectories.csv");
  paths << "method,k,kdt,n,t,x\n";
  for (const StabilityTrajectory& path : result.trajectories)
    for (std::size_t n = 0; n < path.t.size(); ++n)
      paths << path.method << ',' << settings.k << ',' << path.kdt << ',' << n << ',' << path.t[n]
            << ',' << path.x[n] << '\n';

  std::ostream& thresholds = folder.open("thresholds.csv");
  thresholds << "method,k,theory_kdt,measured_kdt,test_equation\n";
  Provenance provenance{"stability", command_line(), {}, {}};
  for (const StabilityThreshold& t : result.thresholds) {
    thresholds << t.method << ',' << settings.k << ',' << t.theory_kdt << ',' << t.measured_kdt
               << ',' << test_equation(t.oscillator) << '\n';
    provenance.results[t.method + ".measured_kdt"] = std::to_string(t.measured_kdt);
  }
  std::string methods;
  for (const std::string& m : settings.methods) methods += (methods.empty() ? "" : ",") + m;
  provenance.parameters = {{"methods", methods},
                           {"k", std::to_string(settings.k)},
                           {"kdt_min", std::to_string(settings.kdt_min)},
                           {"kdt_max", std::to_string(settings.kdt_max)},
                           {"points", std::to_string(settings.points)},
                           {"steps_per_measurement", std::to_string(settings.steps)}};
  write_provenance(folder, provenance);
}

}  // namespace stepwise
