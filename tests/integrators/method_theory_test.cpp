// The theory of methods from their coefficients (integrators/tableau/):
// Butcher's rooted trees, the order conditions in exact rationals, R(z) and
// what it allows, and the multistep error constants and root condition.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "integrators/registry.hpp"
#include "integrators/tableau/formula_methods.hpp"
#include "integrators/tableau/multistep_theory.hpp"
#include "integrators/tableau/order_conditions.hpp"
#include "integrators/tableau/stability_polynomial.hpp"

using namespace stepwise;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const ButcherTable rk4 =
    rational_table({{}, {"1/2"}, {"0", "1/2"}, {"0", "0", "1"}}, {"1/6", "1/3", "1/3", "1/6"});

MultistepFormula formula(const std::vector<const char*>& alpha,
                         const std::vector<const char*>& beta) {
  MultistepFormula f;
  for (const char* a : alpha) f.alpha.push_back(rational_coefficient(a));
  for (const char* b : beta) f.beta.push_back(rational_coefficient(b));
  return f;
}

// BDF k: sum_{j=1..k} (1/j) nabla^j y_{n+k} = h f_{n+k}, expanded into alpha
MultistepFormula bdf(int k) {
  std::vector<double> alpha(std::size_t(k) + 1, 0.0);
  for (int j = 1; j <= k; ++j) {
    // (1/j) (1 - zeta^-1)^j zeta^k: binomial terms
    double binomial = 1.0;
    for (int i = 0; i <= j; ++i) {
      alpha[std::size_t(k - i)] += (i % 2 ? -1.0 : 1.0) * binomial / j;
      binomial = binomial * (j - i) / (i + 1);
    }
  }
  MultistepFormula f;
  for (double a : alpha) f.alpha.push_back(float_coefficient(a));
  for (int j = 0; j <= k; ++j) f.beta.push_back(rational_coefficient(j == k ? "1" : "0"));
  return f;
}

}  // namespace

TEST_CASE("rooted trees: 1, 1, 2, 4, 9, 20, 48, 115 of each order, and sum alpha(t) = (n-1)!",
          "[unit][theory]") {
  // alpha(t) = n! / (sigma(t) gamma(t)) counts the monotone labellings of t
  // (Butcher 2016, sec. 30), which number (n - 1)! over all trees of order n
  const int counts[] = {1, 1, 2, 4, 9, 20, 48, 115};
  for (int n = 1; n <= max_tree_order; ++n) {
    int trees = 0;
    double sum = 0.0, factorial = 1.0;
    for (int k = 2; k <= n; ++k) factorial *= k;
    for (const RootedTree& t : rooted_trees()) {
      if (t.order != n) continue;
      ++trees;
      sum += factorial / double(t.sigma * t.gamma);
    }
    CHECK(trees == counts[n - 1]);
    CHECK(sum == Approx(factorial / n));
  }
}

TEST_CASE("classical RK4 has order 4 exactly, with the exact residuals of the order-5 trees",
          "[unit][theory]") {
  const RungeKuttaTheory theory = runge_kutta_theory(rk4);
  CHECK(theory.exact);
  CHECK(theory.order == 4);
  CHECK(theory.stage_order == 1);
  // b_i c_i^4 = 5/24 against 1/5: residual 1/120
  bool found = false;
  for (const OrderCondition& c : theory.conditions)
    if (rooted_trees()[std::size_t(c.tree)].condition == "b_i c_i^4") {
      CHECK(c.residual.exact == "1/120");
      found = true;
    }
  CHECK(found);
  CHECK(theory.warnings.empty());
}

TEST_CASE("a perturbed table loses exactly the orders it should", "[unit][theory]") {
  // Kutta's third-order method with a_32 = 2 + 1/100 (and a_31 = -1 - 1/100,
  // so c = A 1 still): order 2, the first failing condition b_i a_ij c_j = 1/6
  const ButcherTable kutta = rational_table({{}, {"1/2"}, {"-1", "2"}}, {"1/6", "2/3", "1/6"});
  const ButcherTable perturbed =
      rational_table({{}, {"1/2"}, {"-101/100", "201/100"}}, {"1/6", "2/3", "1/6"});
  CHECK(runge_kutta_theory(kutta).order == 3);
  const RungeKuttaTheory theory = runge_kutta_theory(perturbed);
  CHECK(theory.order == 2);
  for (const OrderCondition& c : theory.conditions) {
    const std::string& sum = rooted_trees()[std::size_t(c.tree)].condition;
    if (sum == "b_i a_ij c_j") {
      CHECK_FALSE(c.satisfied);
      CHECK(c.residual.exact == "1/1200");  // 1/6 * 1/100 * 1/2
    }
    if (sum == "b_i c_i^2") CHECK(c.satisfied);  // c is unchanged
  }
}

TEST_CASE("R(z) of a table, exactly: RK4 and Dormand-Prince, and their intervals on both axes",
          "[unit][theory]") {
  const StabilityFunction R = stability_function(rk4);
  REQUIRE(R.numerator.size() == 5);
  const char* expected[] = {"1", "1", "1/2", "1/6", "1/24"};
  for (int m = 0; m < 5; ++m) CHECK(R.numerator[std::size_t(m)].exact == expected[m]);
  REQUIRE(R.denominator.size() == 1);
  const StabilityIntervals s = stability_intervals(R);
  // RK4: |R(x)| = 1 at x = -2.785293563405 (Hairer & Wanner II, sec. IV.2), |R(iy)| at 2 sqrt(2)
  CHECK_THAT(s.real_limit, WithinRel(2.785293563405, 1e-9));
  CHECK_THAT(s.imaginary_limit, WithinRel(2.0 * std::sqrt(2.0), 1e-9));
  CHECK_FALSE(s.a_stable);
  // Dormand-Prince 5(4): R = sum_{j<=5} z^j/j! + z^6/600, and A^(6) = 3.99e-4
  // (Dormand & Prince 1980, Table 2)
  REQUIRE(find_method("dopri5").info.formula);
  const ButcherTable dp = std::get<ButcherTable>(find_method("dopri5").info.formula->coefficients);
  const StabilityFunction Rdp = stability_function(dp);
  REQUIRE(Rdp.numerator.size() == 7);
  CHECK(Rdp.numerator[6].exact == "1/600");
  CHECK_THAT(runge_kutta_theory(dp).leading_error_norm, WithinRel(3.99e-4, 0.002));
  CHECK(*runge_kutta_theory(dp).embedded_order == 4);
}

TEST_CASE("A- and L-stability from R: Gauss, Radau IIA, the trapezoidal rule, Crouzeix's SDIRK",
          "[unit][theory]") {
  const double r3 = std::sqrt(3.0);
  // Gauss 1 (implicit midpoint): |R(iy)| = 1, |R(-inf)| = 1: A- not L-stable
  const StabilityIntervals gauss1 =
      stability_intervals(stability_function(rational_table({{"1/2"}}, {"1"})));
  CHECK(gauss1.a_stable);
  CHECK_FALSE(gauss1.l_stable);
  CHECK(gauss1.at_infinity == Approx(1.0));
  // Radau IIA, 2 stages: L-stable
  const StabilityIntervals radau = stability_intervals(
      stability_function(rational_table({{"5/12", "-1/12"}, {"3/4", "1/4"}}, {"3/4", "1/4"})));
  CHECK(radau.a_stable);
  CHECK(radau.l_stable);
  CHECK(std::isinf(radau.real_limit));
  // Crouzeix's SDIRK 3, gamma = 1/2 + sqrt(3)/6: A-stable, R(-inf) = 1 - 1/gamma... |.| = sqrt(3) -
  // 1
  ButcherTable sdirk;
  const double g = 0.5 + r3 / 6.0;
  sdirk.A = {{float_coefficient(g), float_coefficient(0.0)},
             {float_coefficient(1 - 2 * g), float_coefficient(g)}};
  sdirk.b = {rational_coefficient("1/2"), rational_coefficient("1/2")};
  sdirk.c = {float_coefficient(g), float_coefficient(1 - g)};
  CHECK(runge_kutta_theory(sdirk).order == 3);
  const StabilityIntervals s = stability_intervals(stability_function(sdirk));
  CHECK(s.a_stable);
  CHECK_FALSE(s.l_stable);
  CHECK_THAT(s.at_infinity, WithinRel(r3 - 1.0, 1e-9));
  // Forward Euler: [-2, 0] on the real axis, nothing on the imaginary one
  const StabilityIntervals euler =
      stability_intervals(stability_function(rational_table({{}}, {"1"})));
  CHECK(euler.real_limit == Approx(2.0));
  CHECK(euler.imaginary_limit == 0.0);
}

TEST_CASE("multistep theory: error constants of Adams and BDF, the root condition, BDF 7",
          "[unit][theory]") {
  // AB3: order 3, C_4 = 3/8 (Hairer, Norsett & Wanner I, Table III.2.1); [-6/11, 0] on the real
  // axis
  const MultistepTheory ab3 =
      multistep_theory(formula({"0", "0", "-1", "1"}, {"5/12", "-16/12", "23/12", "0"}));
  CHECK(ab3.order == 3);
  CHECK(ab3.error_constant.exact == "3/8");
  CHECK(ab3.zero_stable);
  CHECK_THAT(ab3.intervals.real_limit, WithinRel(6.0 / 11.0, 1e-6));
  // BDF2: order 2, error constant -1/3 (C_3 / sigma(1)), A- and L-stable
  const MultistepTheory bdf2 = multistep_theory(formula({"1/3", "-4/3", "1"}, {"0", "0", "2/3"}));
  CHECK(bdf2.order == 2);
  CHECK(bdf2.error_constant.exact == "-1/3");
  CHECK(bdf2.intervals.a_stable);
  CHECK(bdf2.intervals.l_stable);
  // BDF 1..6 are zero-stable, stable on the whole negative real axis, of order k; BDF 7 is not
  // zero-stable
  for (int k = 1; k <= 6; ++k) {
    INFO("BDF" << k);
    const MultistepTheory t = multistep_theory(bdf(k));
    CHECK(t.order == k);
    CHECK(t.zero_stable);
    CHECK(std::isinf(t.intervals.real_limit));
    CHECK(t.intervals.a_stable == (k <= 2));
  }
  const MultistepTheory bdf7 = multistep_theory(bdf(7));
  CHECK(bdf7.order == 7);
  CHECK_FALSE(bdf7.zero_stable);
  double largest = 0.0;
  for (const auto& r : bdf7.rho_roots) largest = std::max(largest, std::abs(r));
  CHECK(largest > 1.0);
  CHECK(bdf7.intervals.real_limit == 0.0);
}

TEST_CASE("rationals: p/q, integers and decimals are exact, anything else is refused",
          "[unit][theory]") {
  CHECK(rational_coefficient("2/4").exact == "1/2");
  CHECK(rational_coefficient("-5/12").exact == "-5/12");
  CHECK(rational_coefficient("0.125").exact == "1/8");
  CHECK(rational_coefficient("-0.1").exact == "-1/10");
  CHECK(float_coefficient(0.75).exact == "3/4");
  CHECK_FALSE(float_coefficient(0.1).is_exact());
  for (const char* bad : {"1/0", "1/-2", "a", "1//2", "", "1.", ".5", "1e3", "1/2/3", " 1"})
    CHECK_THROWS_AS(rational_coefficient(bad), std::invalid_argument);
}
