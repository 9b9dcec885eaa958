#include "systems/particles/particle_system.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "allocation_count.hpp"
#include "integrators/registry.hpp"
#include "systems/damped_oscillator.hpp"
#include "systems/particles/generators.hpp"
#include "systems/particles/scene_reader.hpp"

using namespace stepwise;
using namespace stepwise::particles;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

using stepwise::testing::allocation_count;
using stepwise::testing::counting_allocations;

namespace {

std::unique_ptr<ParticleSystem> system_from(const std::string& toml,
                                            ContactSearch search = ContactSearch::grid) {
  return make_particle_system(read_scene_text(toml, "test.toml"), {.contact_search = search});
}

std::vector<double> initial_state(const ParticleSystem& system) {
  std::vector<double> y(system.dimension());
  system.initial_state(y);
  return y;
}

// A free 2D scene: a damped chain that flies into a cloud of balls
const char* free_scene = R"(
dimension = 2
[collisions]
stiffness = 1e4
[[chains]]
from = [-3.0, 0.0]
to = [-1.0, 0.5]
particles = 6
mass = 0.5
radius = 0.15
stiffness = 200
damping = 0.3
velocity = [4.0, 0.0]
[[ball_boxes]]
lower = [0.0, -1.0]
upper = [2.0, 1.0]
counts = [5, 5]
radius = 0.18
speed = 0.5
walls = false
[[springs]]
between = [0, 7]
stiffness = 10
)";

// A chain of four under gravity, pinned at one end, released off the vertical
std::string swinging_chain(double damping) {
  return R"(
[gravity]
acceleration = [0.0, -9.8]
[[chains]]
from = [0.0, 0.0]
to = [1.5, -0.5]
particles = 4
mass = 0.2
stiffness = 400
pinned = [0]
damping = )" + std::to_string(damping) + "\n";
}

}  // namespace

TEST_CASE("a system runs only the effects its scene calls for", "[unit][particles]") {
  const char* springs_only = R"(
[[particles]]
position = [0, 0]
[[particles]]
position = [1, 0]
[[springs]]
between = [0, 1]
stiffness = 10
)";
  CHECK(system_from(springs_only)->effects() == std::vector<std::string>{"springs"});
  CHECK(system_from(free_scene)->effects() ==
        std::vector<std::string>{"springs", "dampers", "collisions"});
  const char* everything = R"(
[gravity]
acceleration = [0, -9.8]
[collisions]
stiffness = 100
[[particles]]
position = [0, 0]
pinned = true
[[particles]]
position = [1, 0]
[[springs]]
between = [0, 1]
stiffness = 10
damping = 1
)";
  CHECK(system_from(everything)->effects() ==
        std::vector<std::string>{"gravity", "springs", "dampers", "collisions"});
  // A spring between two pinned particles moves nothing and is not an effect
  const char* pinned_pair = R"(
[[particles]]
position = [0, 0]
pinned = true
[[particles]]
position = [1, 0]
pinned = true
mass = 0
[[particles]]
position = [2, 0]
[[springs]]
between = [0, 1]
stiffness = 10
)";
  const auto system = system_from(pinned_pair);
  CHECK(system->effects().empty());
  CHECK(system->dimension() == 4);  // one free particle: [p, v] in 2D
}

TEST_CASE("pinned particles are not in the state but appear in the scene state",
          "[unit][particles]") {
  const auto system = system_from(R"(
dimension = 3
[[particles]]
position = [1, 2, 3]
pinned = true
[[particles]]
position = [4, 5, 6]
velocity = [7, 8, 9]
)");
  REQUIRE(system->dimension() == 6);
  REQUIRE(system->second_order_size() == 3);
  const std::vector<double> y = initial_state(*system);
  std::vector<double> p(6), v(6);
  system->scene_state(y, p, v);
  CHECK(p == std::vector<double>{1, 2, 3, 4, 5, 6});
  CHECK(v == std::vector<double>{0, 0, 0, 7, 8, 9});
}

TEST_CASE("a spring-damper scene matches the damped oscillator's exact solution (rk4, dt 1e-3)",
          "[numeric][particles][acceptance]") {
  // A free mass m on a spring (k, l_ab = 1) and damper c to a pinned anchor, moving along
  // the spring: u = x - l_ab obeys m u'' = -k u - c u', the damped oscillator.
  const auto system = system_from(R"(
[[particles]]
position = [0.0, 0.0]
pinned = true
[[particles]]
position = [1.5, 0.0]
velocity = [0.2, 0.0]
mass = 2.0
[[springs]]
between = [0, 1]
stiffness = 8.0
rest_length = 1.0
damping = 0.6
)");
  DampedOscillator exact;
  exact.set_parameter("m", 2.0);
  exact.set_parameter("k", 8.0);
  exact.set_parameter("c", 0.6);
  exact.set_parameter("x0", 0.5);
  exact.set_parameter("v0", 0.2);
  std::vector<double> y = initial_state(*system);
  SolveOptions options;
  options.dt = 1e-3;
  options.output_every = 100;
  double worst = 0.0;
  const SolveResult result = make_method("rk4")->integrate(
      *system, 0.0, 10.0, y, options, [&](double t, std::span<const double> state) {
        double u[2];
        exact.exact_solution(t, u);
        worst = std::max({worst, std::abs(state[0] - 1.0 - u[0]), std::abs(state[2] - u[1]),
                          std::abs(state[1]), std::abs(state[3])});
      });
  CHECK(result.status == SolveStatus::ok);
  INFO("largest deviation from the exact solution: " << worst);
  CHECK(worst <= 1e-7);
}

TEST_CASE("springs, dampers and collisions conserve linear momentum without gravity",
          "[numeric][particles][acceptance]") {
  // Every pair force has f_b = -f_a, so sum m_a v_a' = 0; any Runge-Kutta method keeps
  // this linear invariant up to round-off.
  const auto system = system_from(free_scene);
  std::vector<double> y = initial_state(*system);
  const Eigen::Vector3d P0 = system->momentum(y);
  REQUIRE(P0.norm() > 1.0);
  for (const char* method : {"rk4", "symplectic-euler"}) {
    std::vector<double> y_n = y;
    SolveOptions options;
    options.dt = 1e-3;
    options.output_every = 50;
    double drift = 0.0;
    std::size_t contacts_seen = 0;
    const SolveResult result = make_method(method)->integrate(
        *system, 0.0, 2.0, y_n, options, [&](double, std::span<const double> state) {
          drift = std::max(drift, (system->momentum(state) - P0).norm());
          if (system->energy(state).collision > 0.0) ++contacts_seen;
        });
    INFO(method << ": largest momentum drift " << drift << " of |P0| = " << P0.norm());
    CHECK(result.status == SolveStatus::ok);
    CHECK(contacts_seen > 5);  // collisions did take part
    CHECK(drift <= 1e-9);
  }
}

TEST_CASE("a scene at rest in equilibrium stays there", "[numeric][particles]") {
  // A mass hanging from a pinned anchor, its spring stretched by m g / k: f = 0
  const auto system = system_from(R"(
[gravity]
acceleration = [0.0, -9.8]
[[particles]]
position = [0.0, 0.0]
pinned = true
[[particles]]
position = [0.0, -1.049]
mass = 0.5
[[springs]]
between = [0, 1]
stiffness = 100.0
rest_length = 1.0
damping = 0.1
)");
  std::vector<double> y = initial_state(*system), dydt(y.size());
  system->derivative(0.0, y, dydt);
  // a = (k (L - l) - m g) / m = (100 * 0.049 - 4.9) / 0.5 = 0 up to the rounding of 1.049
  CHECK_THAT(dydt[3], WithinAbs(0.0, 1e-12));
  const std::vector<double> y0 = y;
  SolveOptions options;
  options.dt = 1e-3;
  make_method("rk4")->integrate(*system, 0.0, 10.0, y, options);
  CHECK_THAT(y[1], WithinAbs(y0[1], 1e-12));
  CHECK_THAT(y[3], WithinAbs(0.0, 1e-12));
}

TEST_CASE("an undamped scene conserves energy as dt -> 0 at least at the method's order",
          "[numeric][particles]") {
  // A swinging chain under gravity (nonlinear): max_t |E(t) - E(0)| = O(h^p), so halving h
  // divides the largest energy error by at least about 2^p
  const auto system = system_from(swinging_chain(0.0));
  const std::vector<double> y0 = initial_state(*system);
  const double E0 = system->energy(y0).total();
  for (const auto& [method, p] : {std::pair{"rk4", 4}, std::pair{"midpoint", 2}}) {
    std::vector<double> errors;
    for (const double h : {1e-3, 5e-4}) {
      std::vector<double> y = y0;
      SolveOptions options;
      options.dt = h;
      double worst = 0.0;
      make_method(method)->integrate(*system, 0.0, 2.0, y, options,
                                     [&](double, std::span<const double> state) {
                                       worst = std::max(worst, std::abs(system->energy(state).total() - E0));
                                     });
      errors.push_back(worst);
    }
    INFO(method << ": " << errors[0] << " -> " << errors[1]);
    CHECK(errors[0] / errors[1] >= std::pow(2.0, p) / 1.25);
  }
}

TEST_CASE("dampers make the energy fall monotonically", "[numeric][particles]") {
  // dE/dt = -sum c ((v_b - v_a) . d)^2 <= 0; checked every 10 steps of rk4 at h = 1e-3,
  // whose own energy error per step, about (omega h)^5 E with omega = sqrt(k/m) ~ 45,
  // stays below 1e-6 E
  const auto system = system_from(swinging_chain(0.5));
  std::vector<double> y = initial_state(*system);
  SolveOptions options;
  options.dt = 1e-3;
  options.output_every = 10;
  std::vector<double> E;
  make_method("rk4")->integrate(*system, 0.0, 3.0, y, options, [&](double, std::span<const double> s) {
    E.push_back(system->energy(s).total());
  });
  const double scale = std::abs(E.front());
  std::size_t rises = 0;
  for (std::size_t n = 1; n < E.size(); ++n)
    if (E[n] > E[n - 1] + 1e-6 * scale) ++rises;
  CHECK(rises == 0);
  CHECK(E.front() - E.back() > 1e3 * 1e-6 * scale);  // a fall far above that tolerance
}

TEST_CASE("collision forces through the grid equal brute force to round-off, any mix of radii",
          "[unit][particles][broad-phase]") {
  for (const char* toml : {free_scene, R"(
[collisions]
stiffness = 1e4
[[ball_boxes]]
lower = [0.0, 0.0]
upper = [2.0, 2.0]
counts = [60, 60]
radius = 0.012
[[particles]]
position = [1.0, 1.0]
radius = 0.5
mass = 10.0
)", R"(
dimension = 3
[collisions]
stiffness = 5e3
[[ball_boxes]]
lower = [0.0, 0.0, 0.0]
upper = [1.0, 1.0, 1.0]
counts = [6, 6, 6]
radius = 0.1
speed = 1.0
)"}) {
    const auto grid = system_from(toml, ContactSearch::grid);
    const auto brute = system_from(toml, ContactSearch::brute_force);
    std::vector<double> y = initial_state(*grid);
    // Squeeze the scene so that many spheres overlap
    for (std::size_t i = 0; i < y.size() / 2; ++i) y[i] *= 0.8;
    std::vector<double> f_grid(y.size()), f_brute(y.size());
    grid->derivative(0.0, y, f_grid);
    brute->derivative(0.0, y, f_brute);
    REQUIRE(grid->energy(y).collision > 0.0);
    CHECK_THAT(grid->energy(y).collision, WithinRel(brute->energy(y).collision, 1e-12));
    double largest = 0.0, difference = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      largest = std::max(largest, std::abs(f_brute[i]));
      difference = std::max(difference, std::abs(f_grid[i] - f_brute[i]));
    }
    // Only the order of summation differs: a few ulps of the largest force
    CHECK(difference <= 1e-13 * largest);
  }
}

TEST_CASE("a derivative evaluation allocates nothing once the buffers are sized",
          "[unit][particles]") {
  // The hot path reuses its buffers: after a first call, operator new is not called
  const auto system = system_from(free_scene);
  std::vector<double> y = initial_state(*system), a(y.size()), b(y.size());
  system->derivative(0.0, y, a);
  const std::size_t before = allocation_count();
  system->derivative(0.0, y, b);
  if (!counting_allocations) WARN("allocations are not counted under AddressSanitizer");
  CHECK(allocation_count() == before);
  CHECK(a == b);
  CHECK(system->counts().derivative == 2);
}

TEST_CASE("coincident particles, zero rest length and spheres overlapping at one point give "
          "finite derivatives, Jacobians and energies", "[unit][particles]") {
  // The documented rule: the direction is (p_b - p_a) / max(L, 1e-100), zero at L = 0
  const auto system = system_from(R"(
dimension = 3
[collisions]
stiffness = 1e4
[[particles]]
position = [1.0, 1.0, 1.0]
velocity = [1.0, 0.0, 0.0]
radius = 0.5
[[particles]]
position = [1.0, 1.0, 1.0]
velocity = [0.0, 1.0, 0.0]
radius = 0.5
[[particles]]
position = [1.0, 1.0, 1.0]
pinned = true
radius = 0.5
[[springs]]
between = [0, 1]
stiffness = 100
rest_length = 0.0
damping = 1.0
[[springs]]
between = [1, 2]
stiffness = 100
rest_length = 0.3
damping = 1.0
)");
  std::vector<double> y = initial_state(*system), dydt(y.size());
  system->derivative(0.0, y, dydt);
  for (const double d : dydt) CHECK(std::isfinite(d));
  stepwise::SparseMatrixCsr J;
  system->sparse_jacobian(0.0, y, J);
  for (const double v : J.value) CHECK(std::isfinite(v));
  CHECK(std::isfinite(system->energy(y).total()));
  // And a run from there stays finite
  SolveOptions options;
  options.dt = 1e-3;
  CHECK(make_method("rk4")->integrate(*system, 0.0, 0.1, y, options).status == SolveStatus::ok);
}
