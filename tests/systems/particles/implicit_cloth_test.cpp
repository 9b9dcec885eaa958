#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <map>
#include <string>
#include <vector>

#include "allocation_count.hpp"
#include "integrators/fixed_step_method.hpp"
#include "integrators/registry.hpp"
#include "systems/particles/generators.hpp"
#include "systems/particles/particle_system.hpp"

using namespace stepwise;
using namespace stepwise::particles;
using stepwise::testing::allocation_count;
using stepwise::testing::counting_allocations;

namespace {

// An n x n stiff cloth (k = 5e4 N/m, 10 g a particle) pinned at two
// corners, falling: at dt = 1e-2, omega dt ~ 60, and backward Euler's Newton
// takes several iterations a step
std::unique_ptr<ParticleSystem> stiff_cloth(int n = 12) {
  Scene scene;
  scene.dimension = 3;
  scene.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  ClothSpec cloth;
  cloth.rows = cloth.columns = n;
  cloth.edge_u = Eigen::Vector3d::UnitX();
  cloth.edge_v = Eigen::Vector3d::UnitZ();
  cloth.mass = 0.01;
  cloth.k = 5e4;
  cloth.k_shear = 2e4;
  cloth.c = 0.5;
  cloth.pinned = {{0, 0}, {0, n - 1}};
  add_cloth(scene, cloth);
  return make_particle_system(scene);
}

struct Run {
  std::vector<double> y;
  SolveStatistics statistics;
  double krylov_iterations =
      0.0;  // from "analytic (BiCGSTAB, multigrid, velocity system: 812 iterations)"
};

Run backward_euler(const ParticleSystem& system,
                   const std::map<std::string, std::string>& settings) {
  Run run;
  run.y.resize(system.dimension());
  system.initial_state(run.y);
  SolveOptions options;
  options.dt = 1e-2;
  options.settings = settings;
  const SolveResult r = make_method("backward-euler")->integrate(system, 0.0, 0.05, run.y, options);
  REQUIRE(r.status == SolveStatus::ok);
  run.statistics = r.statistics;
  const std::string& used = r.statistics.jacobian_source;
  if (const auto colon = used.find(": "); colon != std::string::npos)
    run.krylov_iterations = std::stod(used.substr(colon + 2));
  return run;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  using Map = Eigen::Map<const Eigen::VectorXd>;
  const auto n = static_cast<Eigen::Index>(a.size());
  return (Map(a.data(), n) - Map(b.data(), n)).lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST_CASE("Newton's Krylov solves stop at a relative residual of 1e-3 and take the same steps",
          "[numeric][newton][linear]") {
  const auto system = stiff_cloth();
  const Run inexact = backward_euler(*system, {{"linear_solver", "iterative"}});
  const Run exact =
      backward_euler(*system, {{"linear_solver", "iterative"}, {"linear_rtol", "1e-12"}});
  const Run lu = backward_euler(*system, {{"linear_solver", "sparse"}});
  // Newton stops when its estimate of the error left in a step is within
  // the scaled tolerance |dY_i| <= 1e-12 + 1e-10 |Y_i| (|Y_i| <= 1.1:
  // positions in m, velocities in m/s), and backward Euler does not amplify
  // an earlier step's error: two runs of five steps differ by at most
  // 2 x 5 (1e-12 + 1.1e-10) = 1.11e-9, however the velocity systems were solved
  const double bound = 2 * 5 * (1e-12 + 1.1e-10);
  CHECK(max_difference(inexact.y, lu.y) <= bound);
  CHECK(max_difference(exact.y, lu.y) <= bound);
  // Solving to 1e-3 instead of 1e-12 takes fewer multigrid iterations a
  // solve (each reduces the residual by a similar factor: 12 orders against
  // 3; with the first iterations' faster reduction, a third in all here) and
  // Newton, whose own iterations correct what a solve leaves, at most one
  // more iteration a step
  CHECK(inexact.krylov_iterations <= 0.5 * exact.krylov_iterations);
  CHECK(inexact.statistics.newton_iterations <= exact.statistics.newton_iterations + 5);
}

TEST_CASE(
    "a linearized backward Euler step on the multigrid allocates nothing once its arrays "
    "are sized",
    "[particles][linear][multigrid]") {
  // The hot path reuses its buffers: the Jacobian and its pattern, the
  // velocity system and its copy by blocks, the multigrid's levels, graph
  // and coarsest LU, the Krylov solver's vectors.  After a few steps every
  // array has grown to its size, and a step calls no allocator (malloc,
  // calloc, realloc: operator new's and Eigen's).  A 40 x 40 cloth: 4,794
  // unknowns, a multigrid of several levels.
  for (const std::string jacobian : {"exact", "definite"}) {
    CAPTURE(jacobian);
    const auto system = stiff_cloth(40);
    const std::unique_ptr<Integrator> method = make_method("linearized-backward-euler");
    auto* stepper = dynamic_cast<FixedStepMethod*>(method.get());
    REQUIRE(stepper != nullptr);
    SolveOptions options;
    options.dt = 1e-2;
    options.settings = {{"linear_solver", "iterative"}, {"jacobian", jacobian}};
    std::vector<double> y(system->dimension());
    system->initial_state(y);
    stepper->prepare(*system, options);
    const double dt = *options.dt;
    double t = 0.0;
    for (int step = 0; step < 4; ++step, t += dt) stepper->step(*system, t, dt, y);
    if (!counting_allocations) WARN("allocations are not counted here");
    for (int step = 0; step < 3; ++step, t += dt) {
      const std::size_t before = allocation_count();
      stepper->step(*system, t, dt, y);
      CHECK(allocation_count() == before);
    }
    // On the multigrid throughout: no step fell back to the LU, which allocates
    SolveStatistics statistics;
    stepper->add_statistics(statistics);
    CHECK(statistics.jacobian_source.find("fallback") == std::string::npos);
  }
}
