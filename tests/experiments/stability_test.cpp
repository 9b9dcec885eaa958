#include <catch2/catch.hpp>

#include <cmath>

#include "experiments/stability.hpp"
#include "integrators/registry.hpp"

using namespace stepwise;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("measured real-axis stability thresholds: euler, heun, midpoint 2, rk4 2.785",
          "[numeric][stability]") {
  // |R(-x)| = 1 at x = 2 for 1 + z and 1 + z + z^2/2; at x = 2.7853 for RK4's
  // quartic (Hairer & Wanner, Solving ODEs II, Fig. IV.2.1)
  const auto [method, threshold] = GENERATE(table<std::string, double>(
      {{"euler", 2.0}, {"heun", 2.0}, {"midpoint", 2.0}, {"rk4", 2.785}}));
  const double measured = stability_threshold(
      [method = method](double kdt) { return measured_amplification(method, 10.0, kdt, 16); });
  INFO(method);
  CHECK_THAT(measured, WithinAbs(threshold, 0.005));
  // and it agrees with |R| bisected the same way
  const auto& R = find_method(method).info.stability_function;
  REQUIRE(R);
  CHECK_THAT(stability_threshold([&](double kdt) { return std::abs(R(-kdt)); }),
             WithinRel(measured, 1e-6));
}

TEST_CASE("the measured amplification equals |R(-k dt)| for every own one-step method",
          "[numeric][stability]") {
  const std::string method = GENERATE("euler", "midpoint", "heun", "rk4");
  const auto& R = find_method(method).info.stability_function;
  for (double kdt : {0.1, 0.5, 1.0, 1.9, 2.1, 2.7, 3.0}) {
    INFO(method << " at k dt = " << kdt);
    CHECK_THAT(measured_amplification(method, 10.0, kdt, 16),
               WithinRel(std::abs(R(-kdt)), 1e-12));
  }
}

TEST_CASE("symplectic Euler and Verlet are stable on x'' = -w^2 x up to w dt = 2, measured and stated",
          "[numeric][stability]") {
  // They have no R(z) and cannot take x' = -k x; on the lecture's oscillator
  // the spectral radius of their step is 1 up to w dt = 2 and above 1 beyond
  StabilitySettings settings;
  settings.methods = {"symplectic-euler", "verlet"};
  settings.points = 8;
  const StabilityResult result = run_stability(settings);
  for (const StabilityThreshold& t : result.thresholds) {
    INFO(t.method);
    CHECK(t.oscillator);
    CHECK(t.theory_kdt == 2.0);
    CHECK_THAT(t.measured_kdt, Catch::Matchers::WithinRel(2.0, 1e-6));
  }
  for (const StabilitySample& s : result.samples)
    CHECK((s.amplification <= 1.0 + 1e-12) == (s.kdt <= 2.0));
}
