#include "convergence.hpp"

#include "output/text_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "../integrators/tableau/formula_methods.hpp"
#include "integrators/registry.hpp"
#include "request.hpp"

namespace stepwise {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

double max_abs(std::span<const double> y) {
  double m = 0.0;
  for (double v : y) m = std::max(m, std::abs(v));
  return m;
}

// Step counts N for dt_k geometric in [dt_min, dt_max], largest dt first, no repeats.
std::vector<std::uint64_t> step_counts(double T, double dt_max, double dt_min, int points) {
  std::vector<std::uint64_t> counts;
  std::set<std::uint64_t> seen;
  for (int k = 0; k < points; ++k) {
    const double fraction = points == 1 ? 0.0 : static_cast<double>(k) / (points - 1);
    const double dt = dt_max * std::pow(dt_min / dt_max, fraction);
    const auto N = static_cast<std::uint64_t>(std::max(1.0, std::round(T / dt)));
    if (seen.insert(N).second) counts.push_back(N);
  }
  return counts;
}

// Round-off after N steps: scale * max(1e-13, 10 N eps)
double roundoff_floor(double scale, std::uint64_t N) {
  return scale *
         std::max(1e-13, 10.0 * static_cast<double>(N) * std::numeric_limits<double>::epsilon());
}

}  // namespace

double max_abs_error(std::span<const double> a, std::span<const double> b) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return std::isnan(e) ? inf : e;
}

ConvergenceCase convergence_case(const ReferenceProblem& problem, std::optional<double> until) {
  ConvergenceCase c;
  c.system = &problem;
  c.name = problem.name();
  c.t0 = 0.0;
  c.T = until.value_or(problem.default_end_time());
  c.y0.resize(problem.dimension());
  problem.initial_state(c.y0);
  if (problem.has_exact_solution()) {
    c.reference = [&problem](double t, std::span<double> y) -> std::optional<double> {
      problem.exact_solution(t, y);
      return 0.0;
    };
  } else if (auto reference = problem.reference_at_end();
             reference && c.T == problem.default_end_time()) {
    const double T_ref = problem.default_end_time();
    c.reference = [reference = *reference, T_ref](double t,
                                                  std::span<double> y) -> std::optional<double> {
      if (t != T_ref) return std::nullopt;
      std::copy(reference.begin(), reference.end(), y.begin());
      return 0.0;
    };
  } else {
    // Neither: high-accuracy solves, their error stated
    return solved_convergence_case(problem, problem.name(), c.y0, c.T,
                                   solved_reference(problem, c.y0, c.T));
  }
  std::vector<double> y_T(c.y0.size());
  c.scale = std::max({1.0, max_abs(c.y0), c.reference(c.T, y_T) ? max_abs(y_T) : 0.0});
  return c;
}

ConvergenceCase solved_convergence_case(const OdeSystem& system, std::string name,
                                        std::vector<double> y0, double T,
                                        const ReferenceState& at_T) {
  ConvergenceCase c;
  c.system = &system;
  c.name = std::move(name);
  c.t0 = 0.0;
  c.T = T;
  c.y0 = std::move(y0);
  c.reference = [&system, at_T, y0 = c.y0, T](double t,
                                              std::span<double> y) -> std::optional<double> {
    const ReferenceState r = t == T ? at_T : solved_reference(system, y0, t);
    std::copy(r.y.begin(), r.y.end(), y.begin());
    return r.error;
  };
  c.scale = std::max({1.0, max_abs(c.y0), max_abs(at_T.y)});
  return c;
}

std::string orders_note(const MethodOrders& o) {
  if (!o.global.note.empty()) return "global: " + o.global.note;
  if (!o.local.note.empty()) return "local: " + o.local.note;
  if (!o.adaptive_order.note.empty()) return "adaptive: " + o.adaptive_order.note;
  return "";
}

namespace {

// The fixed-step sweep of one method: global and local errors over dt
void sweep_steps(const ConvergenceCase& c, const std::vector<std::uint64_t>& counts,
                 const MethodEntry& entry, bool have_global, std::span<const double> y_true,
                 double reference_error_T, ConvergenceResult& result, MethodOrders& orders) {
  const double T = c.T - c.t0;
  const std::size_t n = c.y0.size();
  auto method = entry.make();
  const std::uint64_t local_steps = formula_steps(entry.info);
  std::vector<double> y(n);
  std::vector<double> dts, global_errors, local_errors, global_floors, local_floors,
      global_reference, local_reference;
  const std::size_t first = result.points.size();
  for (const std::uint64_t N : counts) {
    const double dt = T / static_cast<double>(N);
    SolveOptions options;
    options.dt = dt;
    options.divergence_factor = inf;  // large-dt blow-ups are recorded as infinite error
    ConvergencePoint point;
    point.method = entry.info.name;
    point.dt = dt;

    // Global error at T
    std::copy(c.y0.begin(), c.y0.end(), y.begin());
    const SolveResult run = method->integrate(*c.system, c.t0, c.T, y, options);
    point.steps = run.statistics.steps;
    point.rhs_evals = run.statistics.rhs_evals;
    point.status = to_string(run.status);
    point.global_error = run.status != SolveStatus::ok ? inf
                         : have_global                 ? max_abs_error(y, y_true)
                                                       : nan;

    // Local error of one step from the true y(t0); a k-step formula's first
    // step comes after the k - 1 of its start method
    std::vector<double> y_one(c.y0), y_one_true(n);
    const double t_one = c.t0 + double(local_steps) * dt;
    const std::optional<double> local_reference_error = c.reference(t_one, y_one_true);
    if (local_reference_error) {
      const SolveResult one = method->integrate(*c.system, c.t0, t_one, y_one, options);
      point.local_error = one.status == SolveStatus::ok ? max_abs_error(y_one, y_one_true) : inf;
    } else {
      point.local_error = nan;
    }
    point.global_floor = roundoff_floor(c.scale, N);
    point.local_floor = roundoff_floor(c.scale, local_steps);
    dts.push_back(dt);
    global_errors.push_back(point.global_error);
    local_errors.push_back(point.local_error);
    global_floors.push_back(point.global_floor);
    local_floors.push_back(point.local_floor);
    global_reference.push_back(reference_error_T);
    point.local_reference_error = local_reference_error.value_or(0.0);
    local_reference.push_back(point.local_reference_error);
    result.points.push_back(point);
  }
  const int p = entry.info.order;
  orders.global = fit_order(dts, global_errors, global_floors, global_reference, p);
  orders.local = fit_order(dts, local_errors, local_floors, local_reference, p > 0 ? p + 1 : 0);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    result.points[first + k].global_fit = orders.global.status[k];
    result.points[first + k].local_fit = orders.local.status[k];
  }
}

// The tolerance sweep of one method: global error against its steps
void sweep_tolerances(const ConvergenceCase& c, const ConvergenceSettings& settings,
                      const MethodEntry& entry, bool have_global, std::span<const double> y_true,
                      double reference_error_T, ConvergenceResult& result, MethodOrders& orders) {
  const double T = c.T - c.t0;
  auto method = entry.make();
  std::vector<double> y(c.y0.size());
  std::vector<double> mean_steps, errors, floors, reference_errors, tolerances;
  const std::size_t first = result.adaptive_points.size();
  const double k_max = std::log10(settings.tol_max), k_min = std::log10(settings.tol_min);
  const int count = static_cast<int>(std::round((k_max - k_min) * settings.per_decade)) + 1;
  for (int i = 0; i < count; ++i) {
    const double tol = std::pow(10.0, k_max - static_cast<double>(i) / settings.per_decade);
    SolveOptions options;
    options.rtol = options.atol = tol;
    options.divergence_factor = inf;
    std::copy(c.y0.begin(), c.y0.end(), y.begin());
    const SolveResult run = method->integrate(*c.system, c.t0, c.T, y, options);
    AdaptivePoint point;
    point.method = entry.info.name;
    point.tolerance = tol;
    point.steps = run.statistics.steps;
    point.rhs_evals = run.statistics.rhs_evals;
    point.mean_step = T / static_cast<double>(std::max<std::uint64_t>(1, run.statistics.steps));
    point.status = to_string(run.status);
    point.global_error = run.status != SolveStatus::ok ? inf
                         : have_global                 ? max_abs_error(y, y_true)
                                                       : nan;
    point.floor = roundoff_floor(c.scale, std::max<std::uint64_t>(1, run.statistics.steps));
    mean_steps.push_back(point.mean_step);
    errors.push_back(point.global_error);
    floors.push_back(point.floor);
    reference_errors.push_back(reference_error_T);
    tolerances.push_back(tol);
    result.adaptive_points.push_back(point);
  }
  orders.adaptive_order = fit_order(mean_steps, errors, floors, reference_errors, entry.info.order);
  // Tolerance proportionality over the fitted points: slope of log(error) against log(tol)
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (std::size_t k = 0; k < tolerances.size(); ++k) {
    result.adaptive_points[first + k].fit = orders.adaptive_order.status[k];
    if (orders.adaptive_order.status[k] != PointStatus::fitted) continue;
    const double x = std::log(tolerances[k]), yk = std::log(errors[k]);
    sx += x, sy += yk, sxx += x * x, sxy += x * yk, m += 1;
  }
  orders.tolerance_exponent = m >= 2 ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : nan;
}

}  // namespace

ConvergenceResult run_convergence(const ConvergenceCase& c, const ConvergenceSettings& settings) {
  const double T = c.T - c.t0;
  const double dt_max = settings.dt_max.value_or(T / 16.0);
  const double dt_min = settings.dt_min.value_or(T / 4096.0);
  require_positive("dt_max", dt_max);
  require_positive("dt_min", dt_min);
  if (dt_min > dt_max) throw UsageError("{dt_min} must not exceed {dt_max}");
  if (dt_max > T) throw UsageError("{dt_max} must not exceed the interval length T");
  if (settings.points < 3) throw UsageError("{points} must be at least 3 to fit an order");
  if (settings.points > 1000) throw UsageError("{points} must be at most 1000");
  require_steps_within("dt_min", T, dt_min);
  if (!(settings.tol_min > 0.0 && settings.tol_min <= settings.tol_max && settings.tol_max < 1.0))
    throw UsageError("tolerances need 0 < {tol_min} <= {tol_max} < 1");
  if (settings.per_decade < 1 || settings.per_decade > 100)
    throw UsageError("{per_decade} must be between 1 and 100");
  if (settings.methods.empty()) throw UsageError("give at least one method with {method}");
  for (const std::string& name : settings.methods) method_by_name(name);  // unknown names first

  ConvergenceResult result;
  result.case_name = c.name;
  result.T = c.T;
  std::vector<double> y_true(c.y0.size());
  const std::optional<double> reference_at_T = c.reference(c.T, y_true);
  result.reference_error = reference_at_T.value_or(0.0);
  const std::vector<std::uint64_t> counts = step_counts(T, dt_max, dt_min, settings.points);

  for (const std::string& name : settings.methods) {
    const MethodEntry& entry = method_by_name(name);
    MethodOrders orders;
    orders.method = name;
    orders.expected_order = entry.info.order;
    orders.theory_order = theoretical_order(entry.info).value_or(-1);
    orders.fixed_step = entry.info.takes_dt();
    orders.adaptive = entry.info.takes_tolerances();
    orders.global.slope = orders.local.slope = orders.adaptive_order.slope = nan;
    orders.tolerance_exponent = nan;
    if (orders.fixed_step)
      sweep_steps(c, counts, entry, reference_at_T.has_value(), y_true, result.reference_error,
                  result, orders);
    else
      orders.global.note = orders.local.note =
          "adaptive only: measured over tolerances, against its steps";
    if (orders.adaptive)
      sweep_tolerances(c, settings, entry, reference_at_T.has_value(), y_true,
                       result.reference_error, result, orders);
    result.orders.push_back(orders);
  }
  return result;
}

namespace {

// A note as the tables write it: parameters by their names (dt_min)
std::string plain(const std::string& note) {
  return "\"" + UsageError::spelled(note, [](std::string_view name) { return std::string(name); }) +
         "\"";
}

}  // namespace

void write_convergence(const ConvergenceResult& result, const ConvergenceSettings& settings,
                       OutputFolder& folder) {
  std::ostream& points = folder.open("convergence.csv");
  points << "problem,method,dt,steps,rhs_evals,global_error,local_error,status,below_floor,"
            "global_floor,local_floor,local_reference_error,global_fit,local_fit\n";
  for (const ConvergencePoint& p : result.points) {
    const bool below =
        p.global_fit == PointStatus::below_roundoff || p.global_fit == PointStatus::below_reference;
    points << result.case_name << ',' << p.method << ',' << p.dt << ',' << p.steps << ','
           << p.rhs_evals << ',' << p.global_error << ',' << p.local_error << ',' << p.status << ','
           << (below ? 1 : 0) << ',' << p.global_floor << ',' << p.local_floor << ','
           << p.local_reference_error << ',' << to_string(p.global_fit) << ','
           << to_string(p.local_fit) << '\n';
  }
  if (!result.adaptive_points.empty()) {
    std::ostream& adaptive = folder.open("adaptive.csv");
    adaptive
        << "problem,method,tolerance,steps,rhs_evals,mean_step,global_error,status,floor,fit\n";
    for (const AdaptivePoint& p : result.adaptive_points)
      adaptive << result.case_name << ',' << p.method << ',' << p.tolerance << ',' << p.steps << ','
               << p.rhs_evals << ',' << p.mean_step << ',' << p.global_error << ',' << p.status
               << ',' << p.floor << ',' << to_string(p.fit) << '\n';
  }

  std::ostream& orders = folder.open("orders.csv");
  orders << "problem,method,expected_order,global_order,local_order,fit_residual,"
            "local_fit_residual,global_points,local_points,global_dt_min,global_dt_max,"
            "adaptive_order,adaptive_points,tolerance_exponent,note,theory_order\n";
  Provenance provenance{"convergence", command_line(), {}, {}};
  for (const MethodOrders& o : result.orders) {
    orders << result.case_name << ',' << o.method << ',' << o.expected_order << ','
           << o.global.slope << ',' << o.local.slope << ',' << o.global.residual << ','
           << o.local.residual << ',' << o.global.points_used << ',' << o.local.points_used << ','
           << o.global.dt_smallest << ',' << o.global.dt_largest << ',' << o.adaptive_order.slope
           << ',' << o.adaptive_order.points_used << ',' << o.tolerance_exponent << ','
           << plain(orders_note(o)) << ',' << o.theory_order << '\n';
    if (o.fixed_step) {
      provenance.results[o.method + ".global_order"] = std::to_string(o.global.slope);
      provenance.results[o.method + ".local_order"] = std::to_string(o.local.slope);
    }
    if (o.adaptive)
      provenance.results[o.method + ".adaptive_order"] = std::to_string(o.adaptive_order.slope);
  }

  provenance.parameters["problem"] = result.case_name;
  if (result.reference_error > 0.0)
    provenance.parameters["reference"] =
        "CVODE BDF at rtol 1e-12; its error, estimated against dopri5 at 1e-12, is " +
        format_number(result.reference_error, 3) + "; errors below 10 times that are not fitted";
  provenance.parameters["until"] = std::to_string(result.T);
  std::string methods;
  for (const std::string& m : settings.methods) methods += (methods.empty() ? "" : ",") + m;
  provenance.parameters["methods"] = methods;
  provenance.parameters["points"] = std::to_string(settings.points);
  provenance.parameters["tolerances"] =
      "rtol = atol = 10^-k from " + std::to_string(settings.tol_max) + " to " +
      std::to_string(settings.tol_min) + ", " + std::to_string(settings.per_decade) + " per decade";
  provenance.parameters["norm"] = "max-abs over the state components";
  provenance.parameters["fit"] =
      "the longest run from the smallest dt above the floors whose segment slopes lie within "
      "0.3 of its least-squares slope (order_fit.hpp)";
  write_provenance(folder, provenance);
}

}  // namespace stepwise
