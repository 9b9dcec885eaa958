// A user's ODE file (systems/ode_file.hpp) in the experiments as a built-in
// problem is: the shipped files read cleanly and solve; order fits against
// an exact solution and against a reference solve; the stable step of a
// linear one from its eigenvalues, measured; trajectories at exact times;
// invariants' drift.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/convergence.hpp"
#include "experiments/problem_stability.hpp"
#include "experiments/request.hpp"
#include "experiments/solve.hpp"
#include "systems/ode_file.hpp"

using namespace stepwise;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

std::unique_ptr<ReferenceProblem> shipped(const std::string& name,
                                          std::vector<std::string>* notes = nullptr) {
  return problem_by_name("ode:" + name, {}, notes);
}

const MethodOrders& orders_of(const ConvergenceResult& result, const std::string& method) {
  for (const MethodOrders& o : result.orders)
    if (o.method == method) return o;
  FAIL("no orders for " << method);
  throw;
}

std::vector<std::vector<double>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      row.push_back(std::stod(line.substr(start, comma - start)));
      start = comma + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("every shipped ODE file reads without a warning and dopri5 solves it to its end",
          "[experiments][ode-file]") {
  const std::vector<std::string> names = shipped_ode_names();
  CHECK(names.size() >= 7);
  for (const std::string& name : names) {
    INFO(name);
    std::vector<std::string> notes;
    auto problem = shipped(name, &notes);
    for (const std::string& note : notes) CHECK_THAT(note, !Contains("warning"));
    const SolveOutcome outcome = run_solve(*problem, {"dopri5", {}, 1e-8, 1e-10, {}, 10'000'000});
    CHECK(outcome.result.status == SolveStatus::ok);
    REQUIRE(outcome.reference);
    // against the exact solution, or a reference solve whose own error is far smaller
    double size = 1.0;
    for (const double v : outcome.y) size = std::max(size, std::abs(v));
    CHECK(outcome.max_error < 1e-5 * size);
    CHECK(outcome.reference->error < 1e-6);
  }
  CHECK_THROWS_WITH(shipped("lotka-voltera"), Contains("no ODE file 'lotka-voltera'") &&
                                                  Contains("did you mean 'ode:lotka-volterra'?"));
}

TEST_CASE(
    "an ODE file's order is fitted against its exact solution and against a reference "
    "solve: the slopes of log(error) against log(dt) are the methods' orders",
    "[experiments][ode-file][order]") {
  // y' = -2 t y, exact exp(-t^2)
  auto gaussian = shipped("gaussian");
  ConvergenceSettings settings;
  settings.methods = {"euler", "heun", "rk4"};
  settings.dt_max = 0.1;
  settings.dt_min = 0.1 / 64;
  settings.points = 7;
  const ConvergenceResult exact = run_convergence(convergence_case(*gaussian, {}), settings);
  CHECK(exact.reference_error == 0.0);
  CHECK_THAT(orders_of(exact, "euler").global.slope, Catch::Matchers::WithinAbs(1.0, 0.1));
  CHECK_THAT(orders_of(exact, "heun").global.slope, Catch::Matchers::WithinAbs(2.0, 0.1));
  CHECK_THAT(orders_of(exact, "rk4").global.slope, Catch::Matchers::WithinAbs(4.0, 0.15));

  // The Brusselator has no exact solution: a CVODE reference at 1e-12, checked by dopri5
  auto brusselator = shipped("brusselator");
  settings.methods = {"midpoint", "rk4"};
  settings.dt_max = 0.05;
  settings.dt_min = 0.05 / 16;
  settings.points = 5;
  const ConvergenceResult solved = run_convergence(convergence_case(*brusselator, {}), settings);
  CHECK(solved.reference_error > 0.0);
  CHECK(solved.reference_error < 1e-8);
  CHECK_THAT(orders_of(solved, "midpoint").global.slope, Catch::Matchers::WithinAbs(2.0, 0.15));
  CHECK_THAT(orders_of(solved, "rk4").global.slope, Catch::Matchers::WithinAbs(4.0, 0.2));
}

TEST_CASE(
    "the stable step on a linear ODE file: |R(lambda dt)| <= 1 for each eigenvalue of "
    "its Jacobian, measured as the spectral radius of the step",
    "[experiments][ode-file][stability]") {
  // u' = -u, v' = u - 100 v: eigenvalues -1 and -100
  auto two_rates = shipped("two-rates");
  ProblemStabilitySettings settings;
  settings.methods = {"euler", "rk4", "backward-euler", "table:ab2", "table:am3"};
  const ProblemStabilityResult result = run_problem_stability(*two_rates, settings);
  CHECK(result.linear);
  CHECK(result.warnings.empty());
  CHECK_THAT(result.spectral_radius, WithinRel(100.0, 1e-12));
  const auto threshold = [&](const std::string& method) {
    for (const ProblemThreshold& t : result.thresholds)
      if (t.method == method) return t;
    FAIL(method);
    throw;
  };
  // forward Euler: |1 + lambda dt| <= 1 for lambda = -100: dt <= 2/100
  CHECK_THAT(threshold("euler").theory_dt, WithinRel(0.02, 1e-6));
  CHECK_THAT(threshold("euler").measured_dt, WithinRel(0.02, 1e-6));
  // RK4's real interval ends at -2.785293563...
  CHECK_THAT(threshold("rk4").theory_dt, WithinRel(0.02785293563, 1e-6));
  CHECK_THAT(threshold("rk4").measured_dt, WithinRel(threshold("rk4").theory_dt, 1e-6));
  CHECK(std::isinf(threshold("backward-euler").theory_dt));
  CHECK(std::isinf(threshold("backward-euler").measured_dt));
  // AB2's real interval is (-1, 0), AM3's (two steps, order 3) (-6, 0)
  CHECK_THAT(threshold("ab2").measured_dt, WithinRel(0.01, 1e-5));
  CHECK_THAT(threshold("am3").measured_dt, WithinRel(0.06, 1e-5));

  // The pendulum from 170 degrees: linearized there it has a growing mode
  auto pendulum = shipped("pendulum");
  settings.methods = {"rk4"};
  const ProblemStabilityResult growing = run_problem_stability(*pendulum, settings);
  CHECK_FALSE(growing.linear);
  REQUIRE(growing.warnings.size() == 2);
  CHECK_THAT(growing.warnings[0], Contains("is not linear"));
  CHECK_THAT(growing.warnings[1], Contains("positive real part"));
  CHECK(std::isnan(growing.thresholds[0].measured_dt));
}

TEST_CASE("solve writes its trajectory at exactly the frame times, and the invariants' drift",
          "[experiments][ode-file][solve]") {
  const fs::path folder = fs::temp_directory_path() / "stepwise-ode-solve";
  fs::remove_all(folder);
  auto pendulum = shipped("pendulum");
  {
    OutputFolder out(folder);
    // forward Euler gains energy on the pendulum: a drift to report
    const SolveOutcome euler = solve_into(out, *pendulum, {"euler", 0.01, {}, {}, {}, 100'000}, {},
                                          0, frame_times(10.0, 0.75));
    out.commit();
    REQUIRE(euler.invariants.size() == 1);
    CHECK(euler.invariants[0].name == "energy");
    CHECK(euler.invariants[0].largest > 1.0);
    bool warned = false;
    for (const std::string& w : euler.warnings) warned |= w.find("energy drifted") != w.npos;
    CHECK(warned);
  }
  const auto rows = csv_rows(folder / "trajectory.csv");
  REQUIRE(rows.size() == 15);  // 0, 0.75, ..., 9.75 and 10
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) CHECK(rows[k][0] == double(k) * 0.75);
  CHECK(rows.back()[0] == 10.0);
  CHECK(rows[0][1] == 2.9670597283903604);
  CHECK(csv_rows(folder / "invariants.csv").size() == rows.size());

  // RK4 at a small step keeps it
  OutputFolder again(folder);
  const SolveOutcome rk4 =
      solve_into(again, *pendulum, {"rk4", 1e-3, {}, {}, {}, 100'000}, {}, 100, {});
  again.commit();
  CHECK(rk4.invariants[0].largest < 1e-6);
  for (const std::string& w : rk4.warnings) CHECK_THAT(w, !Contains("drifted"));
  // every 100th of 10000 steps, and the first: 101 rows
  CHECK(csv_rows(folder / "trajectory.csv").size() == 101);
  fs::remove_all(folder);
}

TEST_CASE("a solve whose reference solve fails is still a result, with a warning",
          "[experiments][ode-file][solve]") {
  // y' = y^2 from 1 blows up at t = 1; forward Euler at dt 0.5 steps over it, CVODE cannot
  std::vector<std::string> notes;
  const auto blow_up = read_ode_text(
      "name = \"blow-up\"\nvariables = [\"y\"]\nuntil = 2\n[initial]\ny = 1\n[equations]\n"
      "y = \"y^2\"\n[jacobian]\n\"dy/dy\" = \"2*y\"\n",
      "blow-up.toml", notes);
  const SolveOutcome outcome = run_solve(*blow_up, {"euler", 0.5, {}, {}, {}, 1000});
  CHECK(outcome.result.status == SolveStatus::ok);
  CHECK_FALSE(outcome.reference);
  REQUIRE(outcome.warnings.size() == 1);
  CHECK_THAT(outcome.warnings[0], Contains("no reference: the reference solve (cvode:bdf) failed"));
}

TEST_CASE("frame times are k dt from k, end at T, and are bounded", "[unit][ode-file]") {
  const std::vector<double> times = frame_times(1.0, 0.1);
  REQUIRE(times.size() == 11);
  for (std::size_t k = 0; k < 10; ++k) CHECK(times[k] == double(k) * 0.1);
  CHECK(times.back() == 1.0);  // not 0.9999999999999999 and then 1
  CHECK(frame_times(1.05, 0.5) == std::vector<double>{0.0, 0.5, 1.0, 1.05});
  CHECK_THROWS_WITH(frame_times(1.0, 1e-7), Contains("more than the limit of 1e+06"));
  CHECK_THROWS_WITH(frame_times(1.0, -1.0), Contains("frame_dt must be finite and > 0"));
}
