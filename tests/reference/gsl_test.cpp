#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "integrators/registry.hpp"
#include "solve_helpers.hpp"
#include "systems/dahlquist.hpp"
#include "systems/oscillator.hpp"
#include "test_systems.hpp"

using namespace stepwise;
using namespace stepwise::testing;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// GSL's y_new control accepts a step when |err_i| <= atol + rtol |y_i| for
// each i (max norm).  An iterated method (Newton or functional iteration)
// stops its iteration at the same error level, which adds up to as much
// again.  On the omega = 1 oscillator local errors travel to T without
// growth, so |y(T) - y_exact(T)| <= steps * m * tol * (1 + |y|), m = 1 for
// explicit one-step methods and 2 for iterated ones.
TEST_CASE("each adaptive GSL method's global error on the oscillator stays within steps*tol and "
          "falls with the tolerance",
          "[numeric][gsl]") {
  const std::string method = GENERATE("gsl:rk2", "gsl:rk4", "gsl:rkf45", "gsl:rkck", "gsl:rk8pd",
                                      "gsl:rk1imp", "gsl:rk2imp", "gsl:rk4imp", "gsl:bsimp",
                                      "gsl:msadams", "gsl:msbdf");
  // rk2, rk1imp and rk2imp need ~1e5 steps at 1e-9; they are checked at looser tolerances
  const bool low_order = method == "gsl:rk1imp" || method == "gsl:rk2imp" || method == "gsl:rk2";
  const bool iterated = find_method(method).info.implicit;
  check_error_bound_and_scaling(method, Oscillator(), 10.0,
                                low_order ? std::vector<double>{1e-4, 1e-7}
                                          : std::vector<double>{1e-6, 1e-9},
                                iterated ? 2.0 : 1.0);
}

TEST_CASE("gsl:rk4 at a fixed step h is two classic RK4 half-steps: it equals our rk4 at h/2 "
          "and costs 12 evaluations per step",
          "[numeric][gsl]") {
  Oscillator problem;
  const double h = 0.1, T = 10.0;
  const Outcome gsl = solve_problem("gsl:rk4", problem, fixed_step(h), T);
  const Outcome ours = solve_problem("rk4", problem, fixed_step(h / 2.0), T);
  REQUIRE(gsl.result.status == SolveStatus::ok);
  CHECK(gsl.result.statistics.steps == 100);
  CHECK(ours.result.statistics.steps == 200);
  // The same arithmetic in a different order: equal to round-off
  for (std::size_t i = 0; i < 2; ++i)
    CHECK_THAT(gsl.y[i], WithinRel(ours.y[i], 1e-9) || WithinAbs(0.0, 1e-12));
  CHECK(gsl.result.statistics.rhs_evals == 12 * gsl.result.statistics.steps);
  CHECK(find_method("gsl:rk4").info.evaluations_per_step == 12);
}

TEST_CASE("each fixed-step GSL method's evaluations per step are what `stepwise methods` says",
          "[unit][gsl]") {
  const std::string method = GENERATE("gsl:rk2", "gsl:rk4", "gsl:rkf45", "gsl:rkck", "gsl:rk8pd");
  Oscillator problem;
  const Outcome out = solve_problem(method, problem, fixed_step(0.1), 1.0);
  REQUIRE(out.result.status == SolveStatus::ok);
  CHECK(out.result.statistics.rhs_evals ==
        static_cast<std::uint64_t>(find_method(method).info.evaluations_per_step) * 10);
}

// The observed order log2(e(h) / e(h/2)) on the oscillator is that of the
// solution a step returns, as read in GSL's source (rk2 returns its
// 3rd-order sum, rkf45 and rkck their 5th-order solutions): at least p and
// below p + 1 (rk8pd shows ~8.8 on this linear problem before round-off
// sets in at ~1e-13).  Step sizes keep the error far above round-off.
TEST_CASE("each one-step GSL method at a fixed step converges with the order its source implies",
          "[numeric][gsl]") {
  struct Case {
    const char* method;
    int order;
    double h;
  };
  const Case c = GENERATE(Case{"gsl:rk2", 3, 0.05}, Case{"gsl:rk4", 4, 0.1},
                          Case{"gsl:rkf45", 5, 0.1}, Case{"gsl:rkck", 5, 0.1},
                          Case{"gsl:rk8pd", 8, 0.8}, Case{"gsl:rk1imp", 1, 0.01},
                          Case{"gsl:rk2imp", 2, 0.05}, Case{"gsl:rk4imp", 4, 0.1});
  Oscillator problem;
  const double T = 10.0;
  const Outcome coarse = solve_problem(c.method, problem, fixed_step(c.h), T);
  const Outcome fine = solve_problem(c.method, problem, fixed_step(c.h / 2.0), T);
  REQUIRE(coarse.result.status == SolveStatus::ok);
  REQUIRE(fine.result.status == SolveStatus::ok);
  const double observed = std::log2(coarse.error / fine.error);
  INFO(c.method << " errors " << coarse.error << ", " << fine.error << " observed " << observed);
  CHECK(observed > c.order - 0.25);
  CHECK(observed < c.order + 1.0);
  CHECK(find_method(c.method).info.order == c.order);
}

TEST_CASE("a fixed-step GSL run is not cut short by an error test it was not given",
          "[unit][gsl]") {
  // dt = 1 on x' = -x: rkf45's error estimate ~1e-3 per step would fail
  // any ordinary driver tolerance; a fixed step has none
  Dahlquist problem;
  const Outcome out = solve_problem("gsl:rkf45", problem, fixed_step(1.0), 1.0);
  CHECK(out.result.status == SolveStatus::ok);
  CHECK(out.result.statistics.steps == 1);
  CHECK(out.result.statistics.rejected_steps == 0);
  const Outcome longer = solve_problem("gsl:rk2", problem, fixed_step(0.7), 1.0);
  CHECK(longer.result.status == SolveStatus::ok);
  CHECK(longer.result.t_reached == 1.0);
  CHECK(longer.result.statistics.steps == 2);  // 0.7, then 0.3 to land on 1
}

TEST_CASE("a GSL Jacobian method refuses a system without a Jacobian before it starts",
          "[unit][gsl]") {
  const std::string method = GENERATE("gsl:rk1imp", "gsl:rk2imp", "gsl:rk4imp", "gsl:bsimp",
                                      "gsl:msbdf");
  DecayWithoutJacobian decay;
  std::vector<double> y{1.0};
  const bool fixed = method != "gsl:msbdf" && method != "gsl:bsimp";
  CHECK_THROWS_AS(make_method(method)->integrate(decay, 0.0, 1.0, y,
                                                 fixed ? fixed_step(0.1) : tolerances(1e-6)),
                  MissingCapability);
  CHECK(decay.counts().derivative == 0);
  CHECK(find_method(method).info.needs_jacobian);
}

TEST_CASE("GSL's multistep methods are adaptive only, the one-step ones take dt or tolerances",
          "[unit][gsl]") {
  Dahlquist problem;
  std::vector<double> y{1.0};
  CHECK_THROWS_AS(make_method("gsl:msbdf")->integrate(problem, 0, 1, y, fixed_step(0.1)),
                  UsageError);
  CHECK_THROWS_AS(make_method("gsl:rk4")->integrate(problem, 0, 1, y, SolveOptions{}), UsageError);
  y = {1.0};
  CHECK(make_method("gsl:rk8pd")->integrate(problem, 0, 1, y, tolerances(1e-8)).status ==
        SolveStatus::ok);
  CHECK_THAT(y[0], WithinAbs(std::exp(-1.0), 1e-7));
}

TEST_CASE("an exception in the derivative crosses GSL's C callback and is rethrown",
          "[unit][gsl]") {
  const std::string method = GENERATE("gsl:rk4", "gsl:msbdf");
  ThrowingDecay decay(5);
  std::vector<double> y{1.0};
  const SolveOptions options = method == "gsl:rk4" ? fixed_step(0.1) : tolerances(1e-6);
  CHECK_THROWS_AS(make_method(method)->integrate(decay, 0.0, 1.0, y, options), std::domain_error);
}

TEST_CASE(
    "a non-finite derivative makes an adaptive one-step GSL method retry with half the "
    "step, and a fixed step cannot retry and fails with GSL's message and the time",
    "[unit][gsl]") {
  const std::string method = GENERATE("gsl:rkf45", "gsl:rk8pd");
  GlitchingDecay adaptive(10);
  std::vector<double> y{1.0};
  const SolveResult retried =
      make_method(method)->integrate(adaptive, 0.0, 2.0, y, tolerances(1e-8));
  INFO(retried.message);
  REQUIRE(retried.status == SolveStatus::ok);
  CHECK(retried.statistics.rejected_steps >= 1);
  // x(2) = e^-2 within the steps * tol bound of a decaying solution
  CHECK_THAT(y[0],
             WithinAbs(std::exp(-2.0), static_cast<double>(retried.statistics.steps) * 1e-8));

  GlitchingDecay fixed(10);
  y = {1.0};
  const SolveResult failed = make_method("gsl:rk4")->integrate(fixed, 0.0, 2.0, y, fixed_step(0.1));
  CHECK(failed.status == SolveStatus::failed);
  CHECK_THAT(failed.message, Contains("gsl_odeiv2_driver_apply_fixed_step") && Contains("at t ="));
  CHECK(failed.t_reached < 2.0);
}
