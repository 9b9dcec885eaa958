// The lab's session (experiments/lab/lab_session.hpp), natively: the C++ the
// page runs.  Its claim is that a method's run taken a piece per animation
// frame ends, bit for bit, where `stepwise simulate --until N*dt` ends.

#include "experiments/lab/lab_session.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "experiments/data_paths.hpp"
#include "experiments/simulate.hpp"
#include "integrators/own_methods.hpp"
#include "integrators/usage_error.hpp"
#include "systems/particles/scene_reader.hpp"

using namespace stepwise;

namespace {

std::string shipped(const std::string& name) {
  std::ifstream in(scene_directory() / (name + ".toml"));
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Every particle's position, then every velocity, after `steps` steps of
// simulate (in memory, no files)
std::vector<double> simulated(const std::string& scene, const std::string& method, double dt,
                              std::uint64_t steps) {
  SimulateRequest request;
  request.scene = scene + ".toml";
  request.scene_text = shipped(scene);
  request.method = method;
  request.dt = dt;
  request.until = static_cast<double>(steps) * dt;
  request.write_files = false;
  request.quiet = true;
  std::vector<double> last;
  request.observe = [&](const particles::ParticleSystem& system, double,
                        std::span<const double> y) {
    const std::size_t n = std::size_t(system.space_dimension()) * system.particle_count();
    last.assign(2 * n, 0.0);
    system.scene_state(y, std::span(last).first(n), std::span(last).subspan(n));
  };
  const SimulateOutcome outcome = run_simulate(request);
  REQUIRE(outcome.result.status == SolveStatus::ok);
  REQUIRE(outcome.result.step_reached == steps);
  return last;
}

std::vector<double> lab_state(const lab::LabSession& session, std::size_t lane) {
  const std::size_t n = std::size_t(session.scene().dimension) * session.scene().particles.size();
  std::vector<double> pv(2 * n);
  session.scene_state(lane, std::span(pv).first(n), std::span(pv).subspan(n));
  return pv;
}

}  // namespace

TEST_CASE("the lab offers our own fixed-step methods, and names them when asked for another",
          "[lab]") {
  std::vector<std::string> names;
  for (const MethodInfo* info : lab::lab_methods()) names.push_back(info->name);
  CHECK(names == std::vector<std::string>{"euler", "symplectic-euler", "midpoint", "heun", "rk4",
                                          "verlet", "backward-euler", "implicit-midpoint",
                                          "trapezoidal", "linearized-backward-euler"});
  lab::LabSession session(shipped("spring"), "spring.toml");
  CHECK_THROWS_WITH(session.start({"dopri5"}, 1e-2),
                    Catch::Contains("no method 'dopri5'") && Catch::Contains("rk4"));
  CHECK_THROWS_WITH(session.start({}, 1e-2), Catch::Contains("one to 4"));
  CHECK_THROWS_WITH(session.start({"euler", "rk4", "heun", "midpoint", "verlet"}, 1e-2),
                    Catch::Contains("one to 4"));
  CHECK_THROWS_AS(session.start({"euler"}, 0.0), UsageError);
}

TEST_CASE("a lab run taken in pieces ends where simulate's one run ends, bit for bit", "[lab]") {
  // Pieces of 7 steps (and a last one of 5): every piece continues the grid
  // t_k = k dt and the divergence bound of the run from t = 0
  struct Case {
    const char* scene;
    double dt;
    std::uint64_t steps;
  };
  for (const Case c : {Case{"spring", 0.02, 40}, Case{"chain", 1e-3, 40},
                       Case{"newtons_cradle", 1e-4, 40}, Case{"bouncing_balls", 1e-3, 40}}) {
    lab::LabSession session(shipped(c.scene), std::string(c.scene) + ".toml");
    for (const MethodInfo* info : lab::lab_methods()) {
      // Time: Newton through the balls' many contacts
      if (std::string(c.scene) == "bouncing_balls" && info->implicit) continue;
      INFO(c.scene << " with " << info->name);
      session.start({info->name}, c.dt);
      for (std::uint64_t done = 0; done < c.steps; done += 7)
        session.advance(std::min<std::uint64_t>(7, c.steps - done));
      REQUIRE(session.lane(0).status == SolveStatus::ok);
      CHECK(session.lane(0).steps == c.steps);
      CHECK(session.lane(0).t == static_cast<double>(c.steps) * c.dt);
      CHECK(lab_state(session, 0) == simulated(c.scene, info->name, c.dt, c.steps));
    }
  }
}

TEST_CASE("methods side by side run on one scene independently", "[lab]") {
  lab::LabSession session(shipped("spring"), "spring.toml");
  session.start({"euler", "symplectic-euler", "rk4"}, 0.02);
  session.advance(10);
  session.advance(10);
  REQUIRE(session.lane_count() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(session.lane(i).steps == 20);
    CHECK(session.lane(i).t == 20 * 0.02);
  }
  // f-evaluations: one a step for the Euler methods, four for RK4
  CHECK(session.lane(0).rhs_evals == 20);
  CHECK(session.lane(1).rhs_evals == 20);
  CHECK(session.lane(2).rhs_evals == 80);
  // Forward Euler gains energy on the undamped spring: E_n = E_0 (1 + (omega dt)^2)^n,
  // omega = 10/s, so (1.04)^20 = 2.19 times
  CHECK(session.lane(0).energy.total() / 0.5 == Approx(std::pow(1.04, 20)).epsilon(1e-12));
  CHECK(session.lane(2).energy.total() == Approx(0.5).epsilon(1e-3));
}

TEST_CASE("a lab run that diverges keeps its last shown state and says when, counting every step",
          "[lab]") {
  // Forward Euler on the spring at dt 0.1 (omega dt = 1): |y| grows by sqrt(2)
  // a step, past 1e8 max(1, |y0|) = 1.1e8 after about 54 steps
  lab::LabSession session(shipped("spring"), "spring.toml");
  session.start({"euler"}, 0.1);
  double t_shown = 0.0;
  std::uint64_t pieces = 0;
  while (session.lane(0).status == SolveStatus::ok && pieces < 100) {
    t_shown = session.lane(0).t;
    session.advance(10);
    ++pieces;
  }
  const lab::Lane& lane = session.lane(0);
  REQUIRE(lane.status == SolveStatus::diverged);
  CHECK(lane.t == t_shown);  // the state of the last piece that ended finite
  for (const double v : lane.y) CHECK(std::abs(v) < 1.1e8);
  CHECK(lane.t_ended > lane.t);
  // The step in the message counts from t = 0, not from the piece's start
  const auto step = static_cast<std::uint64_t>(std::llround(lane.t_ended / 0.1));
  CHECK_THAT(lane.message, Catch::Contains("(step " + std::to_string(step) + ")"));
  CHECK(step > 50);
  // A diverged lane stays where it ended
  session.advance(10);
  CHECK(session.lane(0).t == t_shown);
}

TEST_CASE("a scene the lab cannot read is located in its text", "[lab]") {
  try {
    lab::LabSession("dimension = 2\n[[particles]]\nposition = [0.0, 0.0]\nmass = -1.0\n",
                    "edited.toml");
    FAIL("the scene was read");
  } catch (const particles::SceneError& e) {
    CHECK(e.line() == 4);
    CHECK(e.column() == 8);
    CHECK_THAT(e.what(), Catch::StartsWith("edited.toml:4:8:"));
  }
}

TEST_CASE("a continued run must be of a one-step fixed-step method and start on its grid",
          "[lab]") {
  lab::LabSession session(shipped("spring"), "spring.toml");
  const particles::ParticleSystem& system = session.system();
  std::vector<double> y(system.dimension());
  system.initial_state(y);
  SolveOptions options;
  options.dt = 0.1;
  options.continues = SolveOptions::Continued{0.0, 1.1, 0};
  CHECK_THROWS_WITH(make_rk4()->integrate(system, 0.25, 1.0, y, options),
                    Catch::Contains("on the earlier run's grid"));
  // dopri5 picks its own steps, or runs its own fixed-step loop: no continuing
  CHECK_THROWS_WITH(make_dopri5()->integrate(system, 0.0, 1.0, y, options),
                    Catch::Contains("cannot continue an earlier run"));
}

TEST_CASE("a method the scene cannot take is refused when the run starts, not at a step", "[lab]") {
  // Every particle pinned: no y = [x; v] for Verlet and symplectic Euler
  lab::LabSession session("dimension = 2\n[[particles]]\nposition = [0.0, 0.0]\npinned = true\n",
                          "pinned.toml");
  CHECK_THROWS_AS(session.start({"rk4", "verlet"}, 1e-2), MissingCapability);
  session.start({"rk4"}, 1e-2);
  session.advance(3);
  CHECK(session.lane(0).status == SolveStatus::ok);
}
