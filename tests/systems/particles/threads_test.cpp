// The particle system on several threads gives the bits of one thread: each
// spring's force is computed once and each particle adds its springs' forces
// in the one-thread order, and the methods' element-wise stage sums do not
// depend on how the state is split (OdeSystem::for_each_part).
#include <catch2/catch.hpp>
#include <map>
#include <numeric>
#include <stdexcept>

#include "integrators/registry.hpp"
#include "integrators/usage_error.hpp"
#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene_reader.hpp"
#include "systems/particles/thread_team.hpp"

using namespace stepwise;
using namespace stepwise::particles;

namespace {

// A damped N x N cloth under gravity (N = 48: 2302 free particles, above
// parallel_minimum), pinned at two corners, so it has pair springs and
// springs to anchors
Scene hanging_cloth(std::size_t N) {
  const std::string n = std::to_string(N), last = std::to_string(N - 1);
  return read_scene_text(
      "dimension = 3\n[gravity]\nacceleration = [0.0, -9.81, 0.0]\n"
      "[[cloths]]\nrows = " +
          n + "\ncolumns = " + n +
          "\ncorner = [0.0, 0.0, 0.0]\nedge_u = [1.0, 0.0, 0.0]\n"
          "edge_v = [0.0, 0.0, 1.0]\nmass = 0.01\nstiffness = 5e4\n"
          "shear_stiffness = 2e4\nbending_stiffness = 1e3\ndamping = 0.5\n"
          "pinned = [[0, 0], [0, " +
          last + "]]\n",
      "threads.toml");
}

// A state away from rest, with velocities, so every term of the forces counts
std::vector<double> stirred_state(const ParticleSystem& system) {
  std::vector<double> y(system.dimension());
  system.initial_state(y);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += 1e-3 * std::sin(0.37 * static_cast<double>(i));
  return y;
}

}  // namespace

TEST_CASE("a thread team covers 0 to n once in contiguous chunks, chunk 0 on the caller",
          "[unit][particles][threads]") {
  for (const unsigned threads : {1u, 2u, 3u, 5u}) {
    ThreadTeam team(threads);
    CHECK(team.size() == threads);
    for (const std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{1001}}) {
      std::vector<int> hits(n, 0);
      const auto caller = std::this_thread::get_id();
      std::atomic<int> on_caller{0};
      for (int repeat = 0; repeat < 50; ++repeat)
        team.run(n, [&](std::size_t begin, std::size_t end) {
          if (std::this_thread::get_id() == caller) on_caller += 1;
          for (std::size_t i = begin; i < end; ++i) ++hits[i];
        });
      for (const int h : hits) CHECK(h == 50);
      CHECK(on_caller.load() == 50);  // exactly one chunk per run on the caller
    }
  }
}

TEST_CASE(
    "an exception in the caller's chunk leaves run() after the workers' chunks, and the "
    "team runs on",
    "[unit][particles][threads]") {
  ThreadTeam team(3);
  std::vector<int> hits(300, 0);
  const auto count_then_throw_on_chunk_0 = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
    if (begin == 0) throw std::runtime_error("chunk 0");
  };
  CHECK_THROWS_AS(team.run(hits.size(), count_then_throw_on_chunk_0), std::runtime_error);
  for (const int h : hits) CHECK(h == 1);  // every chunk ran, none is running
  team.run(hits.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
  });
  for (const int h : hits) CHECK(h == 2);
}

TEST_CASE("the derivative on 2, 3 and 4 threads has the bits of 1 thread",
          "[unit][particles][threads]") {
  const Scene scene = hanging_cloth(48);
  const auto one = make_particle_system(scene, {.threads = 1});
  REQUIRE(one->threads() == 1);
  const std::vector<double> y = stirred_state(*one);
  std::vector<double> expected(y.size());
  one->derivative(0.0, y, expected);
  for (const unsigned threads : {2u, 3u, 4u}) {
    const auto many = make_particle_system(scene, {.threads = threads});
    REQUIRE(many->threads() == threads);
    std::vector<double> dydt(y.size(), -1.0);
    many->derivative(0.0, y, dydt);
    CHECK(dydt == expected);  // exact: the same sums in the same order
    // Energies and momenta are per state, not per thread
    CHECK(many->energy(y).total() == one->energy(y).total());
  }
}

TEST_CASE("explicit methods step a threaded cloth to the bits of one thread",
          "[unit][particles][threads]") {
  const Scene scene = hanging_cloth(48);
  const auto one = make_particle_system(scene, {.threads = 1});
  const auto two = make_particle_system(scene, {.threads = 2});
  SolveOptions options;
  options.dt = 1e-4;
  for (const char* method : {"euler", "symplectic-euler", "verlet", "heun", "midpoint", "rk4",
                             "linearized-backward-euler"}) {
    INFO(method);
    std::vector<double> y1 = stirred_state(*one), y2 = y1;
    REQUIRE(make_method(method)->integrate(*one, 0.0, 5e-3, y1, options).status == SolveStatus::ok);
    REQUIRE(make_method(method)->integrate(*two, 0.0, 5e-3, y2, options).status == SolveStatus::ok);
    CHECK(y1 == y2);
    CHECK(y1 != stirred_state(*one));  // it moved
  }
}

TEST_CASE("implicit methods' Krylov solves on a threaded cloth give the bits of one thread",
          "[unit][particles][threads]") {
  // The velocity system's products by rows (sparse_rows.hpp) on the
  // system's threads: BiCGSTAB with the multigrid (Newton's backward Euler),
  // with Jacobi, and CG with the multigrid on the definite form
  const Scene scene = hanging_cloth(48);
  const auto one = make_particle_system(scene, {.threads = 1});
  const auto two = make_particle_system(scene, {.threads = 2});
  struct Case {
    const char* method;
    std::map<std::string, std::string> settings;
    const char* krylov;  // as the run's summary names its solver
  };
  const std::vector<Case> cases = {
      {"backward-euler", {{"linear_solver", "iterative"}}, "(BiCGSTAB, multigrid"},
      {"linearized-backward-euler",
       {{"linear_solver", "iterative"}, {"preconditioner", "jacobi"}},
       "(BiCGSTAB, Jacobi"},
      {"linearized-backward-euler",
       {{"linear_solver", "iterative"}, {"jacobian", "definite"}},
       "(CG, multigrid"}};
  for (const Case& c : cases) {
    INFO(c.method << " " << c.settings.rbegin()->first << " = " << c.settings.rbegin()->second);
    SolveOptions options;
    options.dt = 1e-3;
    options.settings = c.settings;
    // From rest: gravity stretches the springs, so the velocity systems stay
    // definite and no solve falls back to the LU
    std::vector<double> y1(one->dimension());
    one->initial_state(y1);
    std::vector<double> y2 = y1;
    const SolveResult r1 = make_method(c.method)->integrate(*one, 0.0, 4e-3, y1, options);
    const SolveResult r2 = make_method(c.method)->integrate(*two, 0.0, 4e-3, y2, options);
    REQUIRE(r1.status == SolveStatus::ok);
    REQUIRE(r2.status == SolveStatus::ok);
    // The Krylov solver ran, with the same iterations
    INFO(r1.statistics.jacobian_source);
    CHECK_THAT(r1.statistics.jacobian_source, Catch::Matchers::Contains(c.krylov));
    CHECK(r1.statistics.jacobian_source == r2.statistics.jacobian_source);
    CHECK(r1.statistics.newton_iterations == r2.statistics.newton_iterations);
    CHECK_THAT(r1.statistics.jacobian_source, !Catch::Matchers::Contains("LU"));
    CHECK(y1 == y2);
  }
}

TEST_CASE("a small scene runs on one thread, and too many threads are refused",
          "[unit][particles][threads]") {
  // 8 x 8 = 64 particles: below parallel_minimum, a loop is too short to share
  static_assert(48 * 48 - 2 >= ParticleSystemOptions::parallel_minimum);
  CHECK(make_particle_system(hanging_cloth(8), {.threads = 4})->threads() == 1);
  CHECK(make_particle_system(hanging_cloth(48), {.threads = 0})->threads() == hardware_threads());
  CHECK_THROWS_AS(make_particle_system(hanging_cloth(8), {.threads = 100000}), UsageError);
}
