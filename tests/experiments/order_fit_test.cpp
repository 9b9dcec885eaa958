// The order fit (order_fit.hpp): which points it fits and why, and a note
// whenever the slope may not be the method's order.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "experiments/order_fit.hpp"

using namespace stepwise;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

std::vector<double> halving(double dt_max, int n) {
  std::vector<double> dt;
  for (int i = 0; i < n; ++i) dt.push_back(dt_max / std::pow(2.0, i));
  return dt;
}

std::vector<double> zeros(std::size_t n) { return std::vector<double>(n, 0.0); }

}  // namespace

TEST_CASE("the fitted slope of error = C dt^p is p, every point fitted, no note", "[unit][order]") {
  const int p = GENERATE(1, 2, 4, 8);
  const std::vector<double> dt = halving(0.1, 8);
  std::vector<double> error;
  for (double h : dt) error.push_back(3.0 * std::pow(h, p));
  const OrderFit fit = fit_order(dt, error, zeros(8), zeros(8), p);
  CHECK_THAT(fit.slope, WithinAbs(p, 1e-12));
  CHECK(fit.residual < 1e-12);
  CHECK(fit.points_used == 8);
  CHECK(fit.note.empty());
  for (const PointStatus s : fit.status) CHECK(s == PointStatus::fitted);
}

TEST_CASE("errors at the round-off floor or below the reference's error are left out, by name",
          "[unit][order]") {
  // error = dt^4 + 1e-13 noise: below dt ~ 1e-3 the errors are at the floor 1e-12
  const std::vector<double> dt = halving(0.1, 12);
  std::vector<double> error;
  for (double h : dt) error.push_back(std::pow(h, 4) + 1e-13 * (1 + 0.5 * std::sin(1e4 * h)));
  const OrderFit fit = fit_order(dt, error, std::vector<double>(12, 1e-12), zeros(12), 4);
  CHECK_THAT(fit.slope, WithinAbs(4.0, 0.05));
  CHECK(fit.dt_smallest > 1e-3);
  for (std::size_t i = 0; i < dt.size(); ++i)
    CHECK((fit.status[i] == PointStatus::below_roundoff) == (error[i] <= 1e-12));
  // The same errors against a reference whose own error is 1e-11: below 1e-10 they are not fitted
  const OrderFit against = fit_order(dt, error, zeros(12), std::vector<double>(12, 1e-11), 4);
  for (std::size_t i = 0; i < dt.size(); ++i)
    CHECK((against.status[i] == PointStatus::below_reference) == (error[i] <= 1e-10));
}

TEST_CASE("large steps before the asymptotic range are outside it, and the fit stands",
          "[unit][order]") {
  // error = dt (1 + 50 dt^2): order 1 as dt -> 0, bending upward at large dt
  const std::vector<double> dt = halving(1.0, 10);
  std::vector<double> error;
  for (double h : dt) error.push_back(h * (1.0 + 50.0 * h * h));
  const OrderFit fit = fit_order(dt, error, zeros(10), zeros(10), 1);
  CHECK_THAT(fit.slope, WithinAbs(1.0, 0.1));
  CHECK(fit.dt_largest < 0.2);
  CHECK(fit.note.empty());
  CHECK(fit.status.front() == PointStatus::outside_range);  // dt = 1
  CHECK(fit.status.back() == PointStatus::fitted);          // the smallest dt
}

TEST_CASE("a slope that only the smallest steps begin to change is not yet asymptotic: said, with "
          "a smaller dt_min to try",
          "[unit][order]") {
  // error = 1e-4 dt + dt^2: order 2 down to dt ~ 1e-4, then order 1 (symplectic
  // Euler near a whole period of an orbit); the sweep stops at dt = 2.4e-4
  const std::vector<double> dt = halving(0.0625, 9);
  std::vector<double> error;
  for (double h : dt) error.push_back(1e-4 * h + h * h);
  const OrderFit fit = fit_order(dt, error, zeros(9), zeros(9), 1);
  INFO(fit.slope << ": " << fit.note);
  CHECK_FALSE(fit.note.empty());
  CHECK_THAT(fit.note, Contains("{dt_min}"));
  // No point is dropped for its slope: each is fitted or outside the range
  for (const PointStatus s : fit.status)
    CHECK((s == PointStatus::fitted || s == PointStatus::outside_range));
}

TEST_CASE("a clean slope away from the expected order carries a note", "[unit][order]") {
  const std::vector<double> dt = halving(0.1, 8);
  std::vector<double> error;
  for (double h : dt) error.push_back(h * h);
  const OrderFit above = fit_order(dt, error, zeros(8), zeros(8), 1);
  CHECK_THAT(above.note, Contains("above the expected 1"));
  const OrderFit below = fit_order(dt, error, zeros(8), zeros(8), 3);
  CHECK_THAT(below.note, Contains("below the expected 3"));
  CHECK(fit_order(dt, error, zeros(8), zeros(8), 0).note.empty());  // no expected order
}

TEST_CASE("an exact method, a useless reference and a sweep that diverged say so", "[unit][order]") {
  const std::vector<double> dt = halving(0.1, 6);
  const OrderFit exact =
      fit_order(dt, std::vector<double>(6, 1e-16), std::vector<double>(6, 1e-13), zeros(6), 2);
  CHECK(std::isnan(exact.slope));
  CHECK_THAT(exact.note, Contains("round-off level (the method is exact here)"));
  const OrderFit hidden =
      fit_order(dt, std::vector<double>(6, 1e-9), zeros(6), std::vector<double>(6, 1e-8), 2);
  CHECK_THAT(hidden.note, Contains("below ten times the reference's own error"));
  const OrderFit diverged = fit_order(dt, std::vector<double>(6, INFINITY), zeros(6), zeros(6), 2);
  CHECK_THAT(diverged.note, Contains("diverged"));
}
