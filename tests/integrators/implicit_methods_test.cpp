#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "experiments/stability.hpp"
#include "integrators/linear/shifted_linear_solver.hpp"
#include "integrators/own_methods.hpp"
#include "integrators/registry.hpp"
#include "systems/oscillator.hpp"
#include "systems/problem_registry.hpp"

using namespace stepwise;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// A chain of n unit masses joined by linear springs of stiffness k, both
// ends fixed: y = [x; v], x'' = k (x_{i-1} - 2 x_i + x_{i+1}).  Its Jacobian
// is sparse (3 entries per acceleration row), so above 64 states the
// implicit methods pick the sparse LU.
class SpringChain final : public OdeSystem {
 public:
  SpringChain(std::size_t masses, double k) : m_(masses), k_(k) {}
  std::string name() const override { return "spring chain"; }
  std::size_t dimension() const override { return 2 * m_; }
  std::size_t second_order_size() const override { return m_; }
  bool has_sparse_jacobian() const override { return true; }

 protected:
  void evaluate_derivative(double, std::span<const double> y,
                           std::span<double> dydt) const override {
    for (std::size_t i = 0; i < m_; ++i) {
      const double left = i > 0 ? y[i - 1] : 0.0, right = i + 1 < m_ ? y[i + 1] : 0.0;
      dydt[i] = y[m_ + i];
      dydt[m_ + i] = k_ * (left - 2.0 * y[i] + right);
    }
  }
  void evaluate_sparse_jacobian(double, std::span<const double>,
                                SparseMatrixCsr& J) const override {
    J.rows = J.cols = 2 * m_;
    J.row_start.assign(1, 0);
    J.column.clear();
    J.value.clear();
    for (std::size_t i = 0; i < m_; ++i) {  // dx'/dv = I
      J.column.push_back(m_ + i);
      J.value.push_back(1.0);
      J.row_start.push_back(J.value.size());
    }
    for (std::size_t i = 0; i < m_; ++i) {  // dv'/dx = k * tridiag(1, -2, 1)
      for (std::size_t j = (i > 0 ? i - 1 : 0); j <= std::min(i + 1, m_ - 1); ++j) {
        J.column.push_back(j);
        J.value.push_back(j == i ? -2.0 * k_ : k_);
      }
      J.row_start.push_back(J.value.size());
    }
  }

 private:
  std::size_t m_;
  double k_;
};

// y0 = [x; 0] with x_i = sin(wavenumber i): a smooth start for the chain
std::vector<double> chain_start(std::size_t masses, double wavenumber) {
  std::vector<double> y0(2 * masses, 0.0);
  for (std::size_t i = 0; i < masses; ++i) y0[i] = std::sin(wavenumber * static_cast<double>(i));
  return y0;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double difference = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    difference = std::max(difference, std::abs(a[i] - b[i]));
  return difference;
}

}  // namespace

TEST_CASE("implicit methods never grow on x' = -k x, up to k dt = 1000 (A-stability)",
          "[numeric][stability]") {
  // |R(-x)| <= 1 for all x > 0: 1/(1+x) and |1 - x/2| / (1 + x/2)
  const std::string method =
      GENERATE("backward-euler", "implicit-midpoint", "trapezoidal", "linearized-backward-euler");
  const double threshold = stability_threshold(
      [&](double kdt) { return measured_amplification(method, 10.0, kdt, 4); }, 1000.0);
  CHECK(std::isinf(threshold));
}

TEST_CASE("backward Euler damps stiff modes (L-stable), the trapezoidal rule rings",
          "[numeric][stability]") {
  // At k dt = 1e4: R_BE = 1/(1 + 1e4) ~ 1e-4, |R_trap| = (1e4/2 - 1)/(1e4/2 + 1) ~ 0.9996
  CHECK_THAT(measured_amplification("backward-euler", 10.0, 1e4, 4),
             WithinRel(1.0 / (1 + 1e4), 1e-9));
  CHECK_THAT(measured_amplification("trapezoidal", 10.0, 1e4, 4),
             WithinRel((5e3 - 1.0) / (5e3 + 1.0), 1e-9));
}

TEST_CASE("implicit midpoint and trapezoidal rule keep the oscillator's energy exactly",
          "[numeric][energy]") {
  // On a linear system both are the Cayley transform (I - hA/2)^{-1}(I + hA/2),
  // which preserves the quadratic invariant E = (m v^2 + k x^2)/2 exactly
  const std::string method = GENERATE("implicit-midpoint", "trapezoidal");
  Oscillator problem;
  std::vector<double> y{1.0, 0.0};
  const double E0 = problem.energy(y);
  SolveOptions options;
  options.dt = 0.3;
  double worst = 0.0;
  make_method(method)->integrate(problem, 0.0, 1e4 * 0.3, y, options, [&](double, auto state) {
    worst = std::max(worst, std::abs(problem.energy(state) - E0));
  });
  CHECK(worst <= 1e-11);
}

TEST_CASE("backward Euler's energy decays on the undamped oscillator", "[numeric][energy]") {
  // |R(i w h)| = 1 / sqrt(1 + (w h)^2) < 1: E shrinks by 1 / (1 + (w h)^2) per step
  Oscillator problem;
  std::vector<double> y{1.0, 0.0};
  SolveOptions options;
  options.dt = 0.1;
  make_method("backward-euler")->integrate(problem, 0.0, 100 * 0.1, y, options);
  CHECK_THAT(problem.energy(y), WithinRel(0.5 * std::pow(1.0 / (1.0 + 0.01), 100), 1e-8));
}

TEST_CASE("the iterative, sparse LU and dense LU solvers take the same implicit steps",
          "[numeric][linear]") {
  // 100 masses: 200 states, above the dense limit, so the default is the
  // sparse LU of the velocity system S dv = b2 + c Ax b1 (x' = v exactly);
  // BiCGSTAB solves that system too
  SpringChain chain(100, 1e4);
  const std::string method = GENERATE("backward-euler", "trapezoidal", "linearized-backward-euler");
  const std::vector<double> y0 = chain_start(100, 0.1);
  SolveOptions options;
  options.dt = 1e-2;  // k dt^2 = 1: far beyond explicit stability
  struct Choice {
    const char* linear_solver;
    const char* preconditioner;
    const char* described_as;
  };
  std::vector<std::vector<double>> finals;
  for (const Choice& choice :
       {Choice{"dense", "", "analytic (dense LU)"},
        Choice{"iterative", "", "analytic (BiCGSTAB, multigrid, velocity system: "},
        Choice{"iterative", "jacobi", "analytic (BiCGSTAB, Jacobi, velocity system: "},
        Choice{"", "", "analytic (sparse LU, velocity system)"}}) {
    std::vector<double> y = y0;
    SolveOptions o = options;
    if (*choice.linear_solver) o.settings["linear_solver"] = choice.linear_solver;
    if (*choice.preconditioner) o.settings["preconditioner"] = choice.preconditioner;
    o.settings["linear_rtol"] = "1e-12";  // Newton's solves too (their default: 1e-3)
    const SolveResult r = make_method(method)->integrate(chain, 0.0, 0.5, y, o);
    REQUIRE(r.status == SolveStatus::ok);
    INFO(r.statistics.jacobian_source);
    CHECK(r.statistics.jacobian_source.rfind(choice.described_as, 0) == 0);
    CHECK(r.statistics.jacobian_source.find("fallback") == std::string::npos);
    finals.push_back(y);
  }
  // BiCGSTAB solves to a relative residual of 1e-12, and S = I + c^2 k L
  // (L the chain's Laplacian) has condition number <= 1 + 4 k c^2 = 5, so
  // each step is exact to ~5e-12 |dy|; the LUs to round-off
  for (const auto& y : finals) CHECK(max_difference(y, finals[0]) <= 1e-9);
}

TEST_CASE("on a 3000-mass chain the multigrid BiCGSTAB takes the sparse LU's steps",
          "[numeric][linear][multigrid]") {
  // 6000 states: the multigrid has several levels.  S = I + h^2 k L (L the
  // chain's Laplacian, |L| <= 4) has cond <= 1 + 4 k h^2 = 5, so a solve to
  // residual 1e-12 is exact to 5e-12 |dv|_2; ten steps stay under 1e-9.
  SpringChain chain(3000, 1e4);
  const std::vector<double> y0 = chain_start(3000, 0.01);
  SolveOptions options;
  options.dt = 1e-2;
  std::vector<double> lu = y0;
  options.settings = {{"linear_solver", "sparse"}};
  REQUIRE(
      make_method("linearized-backward-euler")->integrate(chain, 0.0, 0.1, lu, options).status ==
      SolveStatus::ok);
  for (const char* preconditioner : {"multigrid", "jacobi"}) {
    std::vector<double> y = y0;
    options.settings = {{"linear_solver", "iterative"}, {"preconditioner", preconditioner}};
    const SolveResult r =
        make_method("linearized-backward-euler")->integrate(chain, 0.0, 0.1, y, options);
    REQUIRE(r.status == SolveStatus::ok);
    const std::string& used = r.statistics.jacobian_source;
    INFO(used);
    CHECK(used.find("velocity system") != std::string::npos);
    CHECK(used.find("fallback") == std::string::npos);
    CHECK(max_difference(y, lu) <= 1e-9);
  }
}

TEST_CASE(
    "a Krylov solve short of its tolerance falls back to the sparse LU for 8 more, doubled while "
    "none converges",
    "[numeric][linear]") {
  // linear_rtol = 1e-30 is below round-off: no BiCGSTAB solve can get there
  // (the true residual stays near 1e-16), so each ends unconverged, at its
  // budget or after its restarts.  Linearized backward Euler factors once per
  // step, and with no solve converging the LU's stretch doubles: of 50 steps,
  // factorizations 1, 10 and 27 try BiCGSTAB (3 fallbacks, then 8, 16 and 32
  // on the LU), all 50 end in the LU of the velocity system, whose steps they
  // take exactly.
  SpringChain chain(100, 1e4);
  const std::vector<double> y0 = chain_start(100, 0.1);
  SolveOptions options;
  options.dt = 1e-2;
  std::vector<double> falling_back = y0, lu = y0;
  options.settings = {{"linear_solver", "iterative"}, {"linear_rtol", "1e-30"}};
  const SolveResult r =
      make_method("linearized-backward-euler")->integrate(chain, 0.0, 0.5, falling_back, options);
  REQUIRE(r.status == SolveStatus::ok);
  REQUIRE(r.statistics.linear_solver_setups == 50);
  CHECK_THAT(
      r.statistics.jacobian_source,
      Catch::Matchers::EndsWith("; sparse LU for 50 of 50 factorizations after 3 fallbacks)"));
  options.settings = {{"linear_solver", "sparse"}};
  REQUIRE(
      make_method("linearized-backward-euler")->integrate(chain, 0.0, 0.5, lu, options).status ==
      SolveStatus::ok);
  CHECK(falling_back == lu);
}

namespace {

// The heat equation on 150 points, u' = k (u_{i-1} - 2 u_i + u_{i+1}): a
// first-order sparse system, so the iterative solver works on I - c J itself
class HeatEquation final : public OdeSystem {
 public:
  std::string name() const override { return "heat equation"; }
  std::size_t dimension() const override { return n_; }
  bool has_sparse_jacobian() const override { return true; }

 protected:
  void evaluate_derivative(double, std::span<const double> u,
                           std::span<double> dudt) const override {
    for (std::size_t i = 0; i < n_; ++i)
      dudt[i] = k_ * ((i > 0 ? u[i - 1] : 0.0) - 2.0 * u[i] + (i + 1 < n_ ? u[i + 1] : 0.0));
  }
  void evaluate_sparse_jacobian(double, std::span<const double>,
                                SparseMatrixCsr& J) const override {
    J.rows = J.cols = n_;
    J.row_start.assign(1, 0);
    J.column.clear();
    J.value.clear();
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = (i > 0 ? i - 1 : 0); j <= std::min(i + 1, n_ - 1); ++j) {
        J.column.push_back(j);
        J.value.push_back(j == i ? -2.0 * k_ : k_);
      }
      J.row_start.push_back(J.value.size());
    }
  }

 private:
  std::size_t n_ = 150;
  double k_ = 1e3;
};

}  // namespace

TEST_CASE("a converged Krylov solve brings the LU's stretch after a fallback back to 8",
          "[numeric][linear]") {
  // The solver alone on the chain's Newton matrices: a solve asked for a
  // relative residual of 1e-30 cannot converge and falls back, one asked for
  // 1e-6 converges.  Factorizations that keep the LU solve without the
  // Krylov solver (its iteration count stays).
  SpringChain chain(100, 1e4);
  const std::vector<double> y = chain_start(100, 0.1);
  std::vector<double> b(y.size(), 1.0), x(y.size());
  ShiftedLinearSolver solver;
  SolveOptions options;
  options.settings = {{"linear_solver", "iterative"}};
  solver.prepare(chain, options);
  // The factorizations from here until the next one on the Krylov solver
  const auto on_the_lu = [&] {
    int count = 0;
    for (;; ++count) {
      solver.factor(chain, 0.0, y, 1e-2);
      const std::uint64_t before = solver.krylov_iterations();
      solver.solve(b, x, 1e-6);
      if (solver.krylov_iterations() != before) return count;
    }
  };
  solver.factor(chain, 0.0, y, 1e-2);
  solver.solve(b, x, 1e-30);
  CHECK(solver.lu_fallbacks() == 1);
  CHECK(on_the_lu() == 8);  // the 8 after a first fallback; the next converged
  solver.solve(b, x, 1e-30);
  CHECK(solver.lu_fallbacks() == 2);
  CHECK(on_the_lu() == 8);  // a converged solve came between: 8 again
  // Two fallbacks with no converged solve between them: 8, then 16
  solver.factor(chain, 0.0, y, 1e-2);  // on the Krylov solver: the last one converged
  solver.solve(b, x, 1e-30);
  solver.solve(b, x, 1e-30);  // on the LU now: no Krylov iterations
  CHECK(solver.lu_fallbacks() == 3);
  for (int k = 0; k < 8; ++k) solver.factor(chain, 0.0, y, 1e-2);
  solver.factor(chain, 0.0, y, 1e-2);  // on the Krylov solver again
  solver.solve(b, x, 1e-30);
  CHECK(solver.lu_fallbacks() == 4);
  CHECK(on_the_lu() == 16);
}

TEST_CASE("a first-order sparse system is solved iteratively on I - c J as a whole",
          "[numeric][linear]") {
  HeatEquation heat;
  const std::string preconditioner = GENERATE("multigrid", "jacobi");
  std::vector<double> y0(150);
  for (std::size_t i = 0; i < 150; ++i)
    y0[i] = std::sin(3.0 * std::numbers::pi * static_cast<double>(i + 1) / 151.0);
  SolveOptions options;
  options.dt = 1e-2;  // k dt = 10: forward Euler's limit is k dt < 1/2
  std::vector<double> iterative = y0, dense = y0;
  options.settings = {{"linear_solver", "iterative"},
                      {"preconditioner", preconditioner},
                      {"linear_rtol", "1e-12"}};  // Newton's solves too (their default: 1e-3)
  const SolveResult r =
      make_method("backward-euler")->integrate(heat, 0.0, 0.2, iterative, options);
  REQUIRE(r.status == SolveStatus::ok);
  INFO(r.statistics.jacobian_source);
  CHECK(r.statistics.jacobian_source.find("velocity system") == std::string::npos);
  CHECK(r.statistics.jacobian_source.find("fallback") == std::string::npos);
  options.settings = {{"linear_solver", "dense"}};
  REQUIRE(make_method("backward-euler")->integrate(heat, 0.0, 0.2, dense, options).status ==
          SolveStatus::ok);
  std::vector<double> sparse = y0;
  options.settings = {};  // 150 states: the sparse LU
  const SolveResult lu = make_method("backward-euler")->integrate(heat, 0.0, 0.2, sparse, options);
  REQUIRE(lu.status == SolveStatus::ok);
  CHECK(lu.statistics.jacobian_source == "analytic (sparse LU)");
  // A = I - h J has cond <= 1 + 4 k h = 41, and backward Euler does not grow
  // errors (|R| <= 1): BiCGSTAB's 1e-12 residual leaves <= 41e-12 per step,
  // under 1e-9 after 20; the two LUs differ by round-off (cond x eps per step)
  for (std::size_t i = 0; i < 150; ++i) {
    CHECK_THAT(iterative[i], WithinAbs(dense[i], 1e-9));
    CHECK_THAT(sparse[i], WithinAbs(dense[i], 1e-12));
  }
}

TEST_CASE("the linear solver's settings are checked", "[linear][errors]") {
  SpringChain chain(100, 1e4);
  std::vector<double> y(200, 0.0);
  SolveOptions options;
  options.dt = 1e-2;
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"preconditioner", "ilu"},
           {"linear_rtol", "0"},
           {"linear_rtol", "1e-8x"},
           {"jacobian", "symmetric"},
           {"jacobian", "definite"}}) {  // the chain has no definite form
    options.settings = {{key, value}};
    INFO(key << " = " << value);
    CHECK_THROWS_AS(make_method("backward-euler")->integrate(chain, 0.0, 0.1, y, options),
                    UsageError);
  }
}

TEST_CASE("a Newton failure is retried in halves, and the run keeps its grid",
          "[numeric][newton]") {
  // Van der Pol (mu = 1000) near its fold x^2 = 1 - 1/(mu h): with h = 1 the
  // backward Euler equation has no root near the solution at t ~ 804; the
  // step is retried as two of h/2 (and so on), and the run goes on to t = 2000
  // in 2000 steps of the user's grid (the driver's own test checks the
  // failure that no splitting saves: fixed_step_driver_test.cpp)
  auto problem = make_problem("van-der-pol");
  std::vector<double> y(2);
  problem->initial_state(y);
  SolveOptions options;
  options.dt = 1.0;
  std::vector<double> frames;
  const SolveResult result = make_method("backward-euler")
                                 ->integrate(*problem, 0.0, 2000.0, y, options,
                                             [&](double t, auto) { frames.push_back(t); });
  CHECK(result.status == SolveStatus::ok);
  CHECK(result.t_reached == 2000.0);
  CHECK(result.statistics.steps == 2000);
  CHECK(result.statistics.newton_failures >= 1);
  CHECK(result.statistics.split_steps >= 1);
  REQUIRE(frames.size() == 2001);
  for (std::size_t n = 0; n < frames.size(); n += 100) CHECK(frames[n] == double(n));
  CHECK(std::isfinite(y[0]));
  CHECK(std::isfinite(y[1]));
}

namespace {

// y' = -y^3: backward Euler's equation from y_0 = 1 with h = 1 is
// Y + Y^3 = 1, whose real root is 0.682327803828019...
class CubicDecay final : public OdeSystem {
 public:
  std::string name() const override { return "cubic decay"; }
  std::size_t dimension() const override { return 1; }
  bool has_jacobian() const override { return true; }

 protected:
  void evaluate_derivative(double, std::span<const double> y,
                           std::span<double> dydt) const override {
    dydt[0] = -y[0] * y[0] * y[0];
  }
  void evaluate_jacobian(double, std::span<const double> y, std::span<double> J) const override {
    J[0] = -3.0 * y[0] * y[0];
  }
};

}  // namespace

TEST_CASE("Newton's contraction rate compares two updates of one matrix",
          "[numeric][newton]") {
  // Newton on F(Y) = Y + Y^3 - 1 from Y_0 = 1 with the matrix F'(1) = 4: its
  // updates Y_0 -> Y_1 -> Y_2 -> Y_3 shrink by 0.18, then by 0.36 > 0.3, so
  // F' is refreshed at Y_3.  The first update with the new matrix is 0.64 of
  // the last with the old one: a ratio of two matrices' updates, not the
  // contraction of either.  Read as slow, it would cost a third
  // factorization (as it once did); the new matrix's updates in fact shrink
  // by 0.008, then 0.016, and four updates with it converge.
  CubicDecay decay;
  std::vector<double> y{1.0};
  SolveOptions options;
  options.dt = 1.0;
  const SolveResult r = make_method("backward-euler")->integrate(decay, 0.0, 1.0, y, options);
  REQUIRE(r.status == SolveStatus::ok);
  CHECK(r.statistics.linear_solver_setups == 2);
  CHECK(r.statistics.newton_iterations == 8);
  CHECK_THAT(y[0], WithinAbs(0.682327803828019, 1e-10));
}
