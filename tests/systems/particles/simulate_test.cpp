#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <cstdlib>
#include <string>

#include "experiments/simulate.hpp"
#include "integrators/solve_support.hpp"
#include "tests/experiments/run_stepwise.hpp"

using namespace stepwise;
using stepwise::testing::read_text;
using stepwise::testing::scratch;
using stepwise::testing::write_text;
namespace fs = std::filesystem;

namespace {

// The exit status of the built `stepwise` run with these arguments; its stderr in `errors`
int exit_status(const std::vector<std::string>& arguments, std::string& errors) {
  const stepwise::testing::Run run = stepwise::testing::run_stepwise(arguments);
  errors = run.errors;
  return run.ended.exited ? run.ended.status : -1;
}

const char* springs_only = R"(
[[particles]]
position = [0.0, 0.0]
pinned = true
[[particles]]
position = [1.2, 0.0]
[[springs]]
between = [0, 1]
stiffness = 50.0
rest_length = 1.0
[simulation]
dt = 0.01
until = 1.0
output_every = 30
)";

}  // namespace

TEST_CASE("simulate writes a frame every N steps, always the first and last, and a summary "
          "naming only the effects that ran", "[unit][simulate][acceptance]") {
  const fs::path folder = scratch("springs-only");
  SimulateRequest request;
  request.scene = write_text(folder / "springs.toml", springs_only);
  request.out = folder / "out";
  const SimulateOutcome outcome = run_simulate(request);
  CHECK(outcome.result.status == SolveStatus::ok);
  CHECK(outcome.effects == std::vector<std::string>{"springs"});
  // 100 steps, every 30th: steps 0, 30, 60, 90 and the last, 100
  CHECK(outcome.frames == 5);
  const std::string summary = read_text(request.out / "summary.json");
  CHECK_THAT(summary, Catch::Matchers::Contains("\"effects\": [\"springs\"]"));
  CHECK_THAT(summary, Catch::Matchers::Contains("\"status\": \"ok\""));
  CHECK_THAT(summary, Catch::Matchers::Contains("\"dt\": 0.01"));
  const std::string trajectory = read_text(request.out / "trajectory.csv");
  CHECK(trajectory.rfind("t,particle,x,y,vx,vy\n0,0,0,0,0,0\n0,1,1.2,0,0,0\n", 0) == 0);
  CHECK(std::count(trajectory.begin(), trajectory.end(), '\n') == 1 + 5 * 2);
  const std::string energy = read_text(request.out / "energy.csv");
  CHECK(energy.rfind("t,kinetic,gravity,spring,collision,total,px,py\n", 0) == 0);
  CHECK(std::count(energy.begin(), energy.end(), '\n') == 1 + 5);
}

TEST_CASE("an implicit run's summary says how its linear systems were solved",
          "[unit][simulate]") {
  const fs::path folder = scratch("implicit-summary");
  SimulateRequest request;
  request.scene = write_text(folder / "springs.toml", springs_only);
  request.out = folder / "out";
  request.method = "backward-euler";
  const SimulateOutcome outcome = run_simulate(request);
  REQUIRE(outcome.result.status == SolveStatus::ok);
  const std::string summary = read_text(request.out / "summary.json");
  CHECK_THAT(summary, Catch::Matchers::Contains("\"jacobian_source\": \"analytic (dense LU)\""));
  CHECK_THAT(summary, Catch::Matchers::Contains(
                          "\"linear_solves\": " + std::to_string(outcome.result.statistics.linear_solves)));
  CHECK(outcome.result.statistics.newton_iterations > 0);
}

TEST_CASE("a diverging run is a result: status diverged, the finite frames kept",
          "[unit][simulate]") {
  // k / m = 1e4 at h = 0.05: omega h = 5, far outside rk4's stability interval (2.785)
  const fs::path folder = scratch("diverged");
  SimulateRequest request;
  request.scene = folder / "stiff.toml";
  request.out = folder / "out";
  request.dt = 0.05;
  request.until = 100.0;
  request.output_every = 1;
  std::string stiff = springs_only;
  write_text(request.scene, stiff.replace(stiff.find("50.0"), 4, "1e4"));
  const SimulateOutcome outcome = run_simulate(request);
  CHECK(outcome.result.status == SolveStatus::diverged);
  CHECK(outcome.result.t_reached < 100.0);
  CHECK_THAT(read_text(request.out / "summary.json"),
             Catch::Matchers::Contains("\"status\": \"diverged\""));
  std::ifstream trajectory(request.out / "trajectory.csv");
  std::string line;
  std::getline(trajectory, line);
  std::size_t rows = 0;
  while (std::getline(trajectory, line)) {
    ++rows;
    CHECK(line.find("nan") == std::string::npos);
    CHECK(line.find("inf") == std::string::npos);
  }
  CHECK(rows == 2 * outcome.frames);
}

TEST_CASE("stepwise simulate refuses a spring to particle 7 of 2 with its line, exit 2 and no "
          "output", "[unit][simulate][acceptance]") {
  const fs::path folder = scratch("bad-scene");
  const fs::path scene = write_text(folder / "bad.toml",
                                    "[[particles]]\nposition = [0, 0]\n[[particles]]\n"
                                    "position = [1, 0]\n[[springs]]\nbetween = [0, 7]\n"
                                    "stiffness = 1\n[simulation]\ndt = 0.01\nuntil = 1\n");
  const fs::path out = folder / "out";
  std::string errors;
  CHECK(exit_status({"simulate", scene.string(), "--out", out.string()}, errors) == 2);
  CHECK_THAT(errors, Catch::Matchers::Contains(scene.string() + ":6:15: particle 7 does not exist"));
  CHECK(!fs::exists(out));
}

TEST_CASE("an unknown method in a scene's [simulation] is located in the scene",
          "[unit][simulate]") {
  const fs::path folder = scratch("bad-scene-method");
  SimulateRequest request;
  request.scene = write_text(folder / "scene.toml", std::string(springs_only) + "method = \"rk5\"\n");
  request.out = folder / "out";
  CHECK_THROWS_WITH(run_simulate(request),
                    Catch::Matchers::StartsWith(request.scene.string() + ":15:10: [simulation] "
                                                "unknown method 'rk5' (did you mean 'rk4'?)"));
  CHECK(!fs::exists(request.out));
}

TEST_CASE("stepwise simulate refuses bad arguments with exit 2 and no output", "[unit][simulate]") {
  const fs::path folder = scratch("bad-arguments");
  const fs::path scene = write_text(folder / "springs.toml", springs_only);
  const fs::path out = folder / "out";
  const auto run = [&](std::vector<std::string> flags, std::string& errors) {
    flags.insert(flags.begin(), {"simulate", scene.string(), "--out", out.string()});
    return exit_status(flags, errors);
  };
  std::string errors;
  // An unknown method, with the nearest name
  CHECK(run({"--method", "rk5"}, errors) == 2);
  CHECK_THAT(errors, Catch::Matchers::Contains("did you mean 'rk4'"));
  // Tolerances given to a fixed-step method, dt given to an adaptive one
  CHECK(run({"--method", "rk4", "--rtol", "1e-6"}, errors) == 2);
  CHECK(run({"--method", "cvode:adams", "--dt", "0.1"}, errors) == 2);
  // dt <= 0, until <= 0
  CHECK(run({"--dt", "-1"}, errors) == 2);
  CHECK(run({"--until", "0"}, errors) == 2);
  // A scene that does not exist
  CHECK(exit_status({"simulate", (folder / "none.toml").string(), "--out", out.string()}, errors) == 2);
  CHECK(!fs::exists(out));
}

namespace {

// A simulate run of `scene_text` (or a shipped scene) with the warnings it gave as they arose
struct Warned {
  SimulateOutcome outcome;
  std::vector<std::string> told;
  fs::path out;
};

Warned simulate_warned(SimulateRequest request, const std::string& folder) {
  Warned warned;
  request.out = warned.out = scratch(folder) / "out";
  request.quiet = true;
  request.warn = [&](const std::string& w) { warned.told.push_back(w); };
  warned.outcome = run_simulate(request);
  return warned;
}

bool any_contains(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

}  // namespace

TEST_CASE("a run that ends ok but gains energy with no energy input says so", "[numeric][particles][warnings]") {
  // Forward Euler through the stiff impact: 1.9 J becomes 9.5e9 J without
  // tripping the divergence test; energy.csv shows it, and now the summary does
  SimulateRequest request;
  request.scene = fs::path(STEPWISE_SOURCE_DIR) / "experiments/scenes/stiff_collision.toml";
  request.method = "euler";
  request.dt = 1e-3;
  const Warned euler = simulate_warned(request, "warn-energy");
  CHECK(euler.outcome.result.status == SolveStatus::ok);
  CHECK(any_contains(euler.outcome.warnings, "the total energy grew"));
  CHECK_FALSE(any_contains(euler.outcome.warnings, "jacobian=definite"));
  CHECK(euler.told == euler.outcome.warnings);
  CHECK_THAT(read_text(euler.out / "summary.json"),
             Catch::Matchers::Contains("\"warnings\": [\"the total energy grew from 1.89 J to 9.52e+09 J"));
  // Backward Euler only takes energy out: no warning
  request.method = "backward-euler";
  CHECK_FALSE(any_contains(simulate_warned(request, "warn-energy-be").outcome.warnings, "energy grew"));
}

TEST_CASE("a linearized run that gains energy on a cloth names the definite Jacobian",
          "[numeric][particles][warnings]") {
  // The stiff cloth at k = 5e6 and dt = 1e-2 (omega dt ~ 600): where springs
  // are compressed, the exact Jacobian has real positive eigenvalues lambda,
  // and the linearized step multiplies those modes by 1 / (1 - dt lambda);
  // the definite form leaves those terms out and its run stays within the bound
  SimulateRequest request;
  request.scene = fs::path(STEPWISE_SOURCE_DIR) / "experiments/scenes/stiff_cloth_5e6.toml";
  request.method = "linearized-backward-euler";
  request.dt = 1e-2;
  request.until = 0.2;
  const Warned exact = simulate_warned(request, "warn-definite");
  REQUIRE(exact.outcome.result.status == SolveStatus::ok);
  CHECK(any_contains(exact.outcome.warnings, "the total energy grew"));
  CHECK(any_contains(exact.outcome.warnings, "the setting jacobian=definite"));
  request.settings["jacobian"] = "definite";
  CHECK_FALSE(any_contains(simulate_warned(request, "warn-definite-2").outcome.warnings,
                           "energy grew"));
  // (A method without a Jacobian gets no such advice: forward Euler's run
  // in the test above.)
}

TEST_CASE("repeated springs and particles that overlap at t = 0 are warned, exact contact is not",
          "[unit][particles][warnings]") {
  const fs::path folder = scratch("warn-scene");
  SimulateRequest request;
  request.method = "rk4";
  request.dt = 1e-3;
  request.until = 0.01;
  request.scene = write_text(folder / "twice.toml", std::string(springs_only) + R"(
[[springs]]
between = [1, 0]
stiffness = 10.0
)");
  CHECK(any_contains(simulate_warned(request, "warn-twice").outcome.warnings,
                     "1 spring repeats a pair already joined (the first: particles 0 and 1)"));
  request.scene = write_text(folder / "overlap.toml", R"(
[collisions]
stiffness = 1e4
[[particles]]
position = [0.0, 0.0]
radius = 0.5
[[particles]]
position = [0.6, 0.0]
radius = 0.5
)");
  CHECK(any_contains(simulate_warned(request, "warn-overlap").outcome.warnings,
                     "overlap each other or a wall at t = 0: 800 J"));  // (1/2) 1e4 0.4^2
  // The bouncing balls start on their lattice, apart: nothing to warn
  request.scene = fs::path(STEPWISE_SOURCE_DIR) / "experiments/scenes/bouncing_balls.toml";
  CHECK(simulate_warned(request, "warn-balls").outcome.warnings.empty());
}

TEST_CASE("a trajectory above 100 MB is warned before the run, with the output_every that thins it",
          "[unit][particles][warnings]") {
  // 1001 frames of a 100 x 100 box of balls: about 950 MB.  The warning comes
  // before any step, so the test stops the run there
  const fs::path folder = scratch("warn-size");
  SimulateRequest request;
  request.scene = write_text(folder / "box.toml", R"(
[collisions]
stiffness = 1e4
[[ball_boxes]]
lower = [0.0, 0.0]
upper = [10.0, 10.0]
counts = [100, 100]
)");
  request.method = "rk4";
  request.dt = 1e-3;
  request.until = 1.0;
  request.out = folder / "out";
  std::string said;
  request.warn = [&](const std::string& w) {
    said = w;
    throw std::runtime_error("stopped");
  };
  CHECK_THROWS_WITH(run_simulate(request), "stopped");
  CHECK_THAT(said, Catch::Matchers::StartsWith("trajectory.csv will be about 9"));
  CHECK_THAT(said, Catch::Matchers::EndsWith(": {output_every} 10 keeps it near 100 MB"));
  CHECK_FALSE(fs::exists(request.out));
}

TEST_CASE("the size trajectory.csv is estimated at is the size it has", "[unit][particles][warnings]") {
  // The estimate, 19 bytes a number, against the cloth's file over 0.05 s
  SimulateRequest request;
  request.scene = fs::path(STEPWISE_SOURCE_DIR) / "experiments/scenes/cloth.toml";
  request.until = 0.05;
  request.output_every = 1;
  const Warned cloth = simulate_warned(request, "warn-estimate");
  const double frames = cloth.outcome.frames, particles = 32 * 32;
  const double estimate = frames * particles * 7 * 19.0;
  const double actual = static_cast<double>(fs::file_size(cloth.out / "trajectory.csv"));
  CHECK_THAT(actual, Catch::Matchers::WithinRel(estimate, 0.15));
  // The time spent writing is reported apart from the integration's
  CHECK(cloth.outcome.write_seconds > 0.0);
  CHECK_THAT(read_text(cloth.out / "summary.json"), Catch::Matchers::Contains("\"write_seconds\": "));
}

TEST_CASE("no output file holds a non-finite number, whatever the scene's magnitudes",
          "[numeric][particles][reliability]") {
  // Speeds of 1e308 (their kinetic energy overflows) are refused where they
  // are written; a scene within the reader's 1e100 whose energies would still
  // overflow (a mass of 1e95 at 1e100 m/s under a gravity of 1e100) is refused
  // before anything is written; a run that diverges stops at the magnitude up
  // to which its energies are finite, and what it wrote is finite
  const fs::path folder = scratch("finite-files");
  SimulateRequest request;
  request.method = "euler";
  request.dt = 1e-3;
  request.until = 0.2;
  request.quiet = true;
  request.out = folder / "out";
  request.scene = write_text(folder / "fast.toml",
                             "[[ball_boxes]]\nlower = [0, 0]\nupper = [1, 1]\ncounts = [2, 2]\n"
                             "speed = 1e308\n");
  CHECK_THROWS_WITH(run_simulate(request), Catch::Matchers::Contains("5:9: 'speed' must be at most 1e100"));
  request.scene = write_text(folder / "heavy.toml", R"(
[gravity]
acceleration = [0.0, -1e100]
[[particles]]
position = [0.0, 0.0]
velocity = [1e100, 0.0]
mass = 1e95
)");
  CHECK_THROWS_WITH(run_simulate(request), Catch::Matchers::Contains("its energies would overflow"));
  CHECK_FALSE(fs::exists(request.out));
  request.scene = fs::path(STEPWISE_SOURCE_DIR) / "experiments/scenes/stiff_chain.toml";
  const SimulateOutcome outcome = run_simulate(request);
  CHECK(outcome.result.status == SolveStatus::diverged);
  for (const char* file : {"trajectory.csv", "energy.csv", "summary.json"}) {
    const std::string text = read_text(request.out / file);
    INFO(file);
    CHECK(text.find("inf") == std::string::npos);
    CHECK(text.find("nan") == std::string::npos);
  }
}

TEST_CASE("a state that is not finite is diverged even when the divergence bound is infinite",
          "[unit][integrators][reliability]") {
  // 1e8 max(1, |y0|) overflows to inf for |y0| ~ 1e301; inf passed !(|v| <= inf)
  const std::vector<double> y0{1e301};
  SolveOptions options;
  const DivergenceGuard guard(y0, options);
  CHECK(guard.diverged(std::vector<double>{INFINITY}));
  CHECK(guard.diverged(std::vector<double>{NAN}));
  CHECK_FALSE(guard.diverged(std::vector<double>{1e305}));
  options.largest_magnitude = 1e150;
  CHECK(DivergenceGuard(y0, options).diverged(std::vector<double>{1e151}));
}

TEST_CASE("a long run says it is alive in a log: a progress line every interval on a non-terminal stderr",
          "[unit][particles][progress]") {
  // The test's stderr is a file, not a terminal; the interval (10 s by
  // default) is shortened so that a short run shows it
  ::setenv("STEPWISE_PROGRESS_SECONDS", "0.001", 1);
  const fs::path out = scratch("progress") / "out";
  std::string errors;
  const int status = exit_status({"simulate", std::string(STEPWISE_SOURCE_DIR) +
                                  "/experiments/scenes/cloth.toml", "--until", "0.1",
                                  "--out", out.string()}, errors);
  ::unsetenv("STEPWISE_PROGRESS_SECONDS");
  CHECK(status == 0);
  CHECK_THAT(errors, Catch::Matchers::Contains("progress: [1/1 "));
  CHECK_THAT(errors, Catch::Matchers::Contains("simulate cloth.toml (rk4)"));
  CHECK(errors.find('\r') == std::string::npos);  // whole lines, no redraws
  // --quiet says nothing
  ::setenv("STEPWISE_PROGRESS_SECONDS", "0.001", 1);
  exit_status({"simulate", std::string(STEPWISE_SOURCE_DIR) + "/experiments/scenes/cloth.toml",
               "--until", "0.1", "--quiet", "--out", (scratch("progress-quiet") / "out").string()},
              errors);
  ::unsetenv("STEPWISE_PROGRESS_SECONDS");
  CHECK(errors.find("progress:") == std::string::npos);
}
