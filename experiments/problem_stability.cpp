#include "problem_stability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "integrators/registry.hpp"
#include "integrators/tableau/formula_methods.hpp"
#include "output/text_table.hpp"
#include "request.hpp"
#include "stability.hpp"

namespace stepwise {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr std::size_t max_components = 200;

// e' = J e, J fixed (row-major): the problem's linear part.  Keeps the
// problem's second-order structure, which J = [[0, I], [A, B]] preserves.
class LinearPart final : public OdeSystem {
 public:
  LinearPart(std::vector<double> J, std::size_t n, std::size_t second_order)
      : J_(std::move(J)), n_(n), second_order_(second_order) {}
  std::string name() const override { return "linear part"; }
  std::size_t dimension() const override { return n_; }
  bool has_jacobian() const override { return true; }
  std::size_t second_order_size() const override { return second_order_; }

 protected:
  void evaluate_derivative(double, std::span<const double> e, std::span<double> de) const override {
    for (std::size_t i = 0; i < n_; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < n_; ++j) sum += J_[i * n_ + j] * e[j];
      de[i] = sum;
    }
  }
  void evaluate_jacobian(double, std::span<const double>, std::span<double> J) const override {
    std::copy(J_.begin(), J_.end(), J.begin());
  }

 private:
  std::vector<double> J_;
  std::size_t n_, second_order_;
};

double norm(std::span<const double> e) {
  double sum = 0.0;
  for (const double v : e) sum += v * v;
  return std::sqrt(sum);
}

// The growth per step of the method at step h on e' = J e.  A one-step
// method's step is a matrix S (linear in e for a linear system): its spectral
// radius, S built column by column from one step of each unit vector, which
// also sees neutral stability (|R| = 1 on the imaginary axis) exactly.  A
// multistep formula carries past values: the growth (|e_2M| / |e_M|)^(1/M)
// after its settle, the dominant mode by then alone.
double measured_growth(const MethodEntry& method, const LinearPart& system, double h, int steps) {
  const std::size_t n = system.dimension();
  SolveOptions options;
  options.dt = h;
  options.divergence_factor = inf;  // growth is the measurement here
  if (formula_steps(method.info) == 1) {
    Eigen::MatrixXd S(n, n);
    std::vector<double> e(n);
    for (std::size_t j = 0; j < n; ++j) {
      std::fill(e.begin(), e.end(), 0.0);
      e[j] = 1.0;
      if (method.make()->integrate(system, 0.0, h, e, options).status != SolveStatus::ok)
        return inf;
      for (std::size_t i = 0; i < n; ++i) S(Eigen::Index(i), Eigen::Index(j)) = e[i];
    }
    const Eigen::EigenSolver<Eigen::MatrixXd> eigen(S, false);
    if (eigen.info() != Eigen::Success) return inf;
    return eigen.eigenvalues().cwiseAbs().maxCoeff();
  }
  const auto [settle, measured] = growth_window(method.info, steps);
  const int from = settle + measured;
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i)
    e[i] = 1.0 + std::fmod(0.6180339887498949 * double(i + 1), 1.0);  // every mode, unevenly
  // The norm at step `from`, and the last one after it still far above
  // underflow (a fast decay reaches 1e-300 long before 2M steps)
  double settled = 0.0, last = 0.0;
  std::uint64_t step = 0, last_step = 0;
  const SolveResult run = method.make()->integrate(
      system, 0.0, double(from + measured) * h, e, options, [&](double, std::span<const double> y) {
        const double size = norm(y);
        if (step == std::uint64_t(from)) settled = size;
        if (step > std::uint64_t(from) && size > 1e-200 && settled > 1e-200) {
          last = size;
          last_step = step;
        }
        ++step;
      });
  if (run.status != SolveStatus::ok) return inf;
  if (!(settled > 1e-200)) return 0.0;  // decayed below 1e-200 by then: no mode grows
  if (last_step == 0) return 0.0;
  return std::pow(last / settled, 1.0 / double(last_step - std::uint64_t(from)));
}

// Work of the bisection (about 60 probes), in multiply-adds, refused above 1e10.
double estimated_work(const MethodInfo& method, std::size_t n, int steps) {
  const double n2 = double(n) * double(n);
  if (formula_steps(method) == 1) return 60.0 * (double(n) * 8.0 * n2 + 25.0 * n2 * double(n));
  const auto [settle, measured] = growth_window(method, steps);
  return 60.0 * 2.0 * double(settle + 2 * measured) * n2;
}

}  // namespace

ProblemStabilityResult run_problem_stability(const ReferenceProblem& problem,
                                             const ProblemStabilitySettings& settings) {
  const std::size_t n = problem.dimension();
  if (n > max_components)
    throw UsageError("the stability of a problem is measured on its dense Jacobian, up to " +
                     std::to_string(max_components) + " components; " + problem.name() + " has " +
                     std::to_string(n) + " (for a scene, use step-limit)");
  if (!problem.has_jacobian())
    throw UsageError(problem.name() + " has no Jacobian, whose eigenvalues this experiment needs");
  if (settings.methods.empty()) throw UsageError("give at least one method with {method}");
  if (settings.steps < 10 || settings.steps > 100000)
    throw UsageError("{steps} must be from 10 to 100000");

  ProblemStabilityResult result;
  result.problem = problem.name();
  std::vector<double> y0(n), J(n * n), elsewhere(n * n), y1(n);
  problem.initial_state(y0);
  problem.jacobian(0.0, y0, J);
  // Another state and time: a linear problem has the same J there
  for (std::size_t i = 0; i < n; ++i) y1[i] = y0[i] * 1.25 + 0.5;
  problem.jacobian(0.5 * problem.default_end_time(), y1, elsewhere);
  double scale = 0.0, change = 0.0;
  for (std::size_t k = 0; k < J.size(); ++k) {
    scale = std::max(scale, std::abs(J[k]));
    change = std::max(change, std::abs(J[k] - elsewhere[k]));
  }
  result.linear = change <= 1e-9 * std::max(scale, 1e-300);
  if (!result.linear)
    result.warnings.push_back(problem.name() + " is not linear: its Jacobian changes by up to " +
                              format_number(change, 3) +
                              " between states, so these are the thresholds of its linearization "
                              "at the start, a local estimate only");

  Eigen::MatrixXd matrix(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) matrix(Eigen::Index(i), Eigen::Index(j)) = J[i * n + j];
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(matrix, false);
  if (eigen.info() != Eigen::Success)
    throw std::runtime_error("the eigenvalues of " + problem.name() +
                             "'s Jacobian did not converge");
  for (Eigen::Index i = 0; i < eigen.eigenvalues().size(); ++i) {
    result.eigenvalues.push_back(eigen.eigenvalues()[i]);
    result.spectral_radius = std::max(result.spectral_radius, std::abs(eigen.eigenvalues()[i]));
  }
  if (!(result.spectral_radius > 0.0))
    throw UsageError(problem.name() + "'s Jacobian has only zero eigenvalues: no step is limited");
  // A mode that grows by itself makes every method grow: no step is stable.
  // The theory is then that of the other modes, and nothing is measured.
  bool growing = false;
  for (const std::complex<double>& lambda : result.eigenvalues)
    if (lambda.real() > 1e-12 * result.spectral_radius) {
      growing = true;
      result.warnings.push_back(
          "the eigenvalue " + format_number(lambda.real(), 4) +
          (lambda.imag() != 0.0 ? (lambda.imag() > 0 ? " + " : " - ") +
                                      format_number(std::abs(lambda.imag()), 4) + "i"
                                : std::string()) +
          " has a positive real part: that mode grows by itself, whatever the method; the theory "
          "column is that of the other modes, and nothing is measured");
      break;
    }

  const LinearPart linear(J, n, problem.second_order_size());
  const double rho = result.spectral_radius;
  for (const std::string& name : settings.methods) {
    const MethodEntry& method = method_by_name(name);
    if (!method.info.takes_dt())
      throw UsageError("method '" + name +
                       "' is adaptive: it has no fixed-step form, whose growth per step this "
                       "experiment measures");
    resolve_request({name, 1.0 / rho, {}, {}, {}, 100'000'000}, linear, 0.0, 1.0 / rho);
    if (const double work = estimated_work(method.info, n, settings.steps); work > 1e10)
      throw UsageError("measuring " + name + " on " + problem.name() + " (" + std::to_string(n) +
                       " components) would take some " + format_number(work, 2) +
                       " multiply-adds, more than the limit of 1e10: try fewer {steps} or a "
                       "smaller problem");
    ProblemThreshold t{method.info.name, nan, nan};
    if (!growing)
      t.measured_dt = stability_threshold([&](double x) {
                        return measured_growth(method, linear, x / rho, settings.steps);
                      }) /
                      rho;
    if (const auto& R = method.info.stability_function)
      t.theory_dt = stability_threshold([&](double x) {
                      double g = 0.0;
                      for (const std::complex<double>& lambda : result.eigenvalues)
                        if (lambda.real() <= 1e-12 * rho)
                          g = std::max(g, std::abs(R(lambda * (x / rho))));
                      return g;
                    }) /
                    rho;
    result.thresholds.push_back(t);
  }
  return result;
}

void write_problem_stability(const ProblemStabilityResult& result,
                             const ProblemStabilitySettings& settings, OutputFolder& folder) {
  std::ostream& thresholds = folder.open("problem_thresholds.csv");
  thresholds << "method,problem,spectral_radius,theory_dt,measured_dt,linear\n";
  Provenance provenance{"problem-stability", command_line(), {}, {}};
  for (const ProblemThreshold& t : result.thresholds) {
    thresholds << t.method << ',' << result.problem << ',' << result.spectral_radius << ','
               << t.theory_dt << ',' << t.measured_dt << ',' << (result.linear ? 1 : 0) << '\n';
    provenance.results[t.method + ".measured_dt"] = format_number(t.measured_dt, 6);
    provenance.results[t.method + ".theory_dt"] = format_number(t.theory_dt, 6);
  }
  std::ostream& eigenvalues = folder.open("eigenvalues.csv");
  eigenvalues << "re,im\n";
  for (const std::complex<double>& lambda : result.eigenvalues)
    eigenvalues << lambda.real() << ',' << lambda.imag() << '\n';
  std::string methods;
  for (const std::string& m : settings.methods) methods += (methods.empty() ? "" : ",") + m;
  provenance.parameters = {{"problem", result.problem},
                           {"methods", methods},
                           {"steps_per_measurement", std::to_string(settings.steps)},
                           {"linear", result.linear ? "yes" : "no"}};
  for (std::size_t i = 0; i < result.warnings.size(); ++i)
    provenance.results["warning " + std::to_string(i + 1)] = result.warnings[i];
  write_provenance(folder, provenance);
}

}  // namespace stepwise
