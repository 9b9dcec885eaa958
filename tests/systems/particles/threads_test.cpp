// The particle system on several threads gives the bits of one thread: each
// particle adds its springs' forces in the one-thread order (by blocks of
// particles, or in two passes), and the methods' element-wise stage sums do
// not depend on how the state is split (OdeSystem::for_each_part).
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "integrators/registry.hpp"
#include "integrators/usage_error.hpp"
#include "systems/particles/effects.hpp"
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

// Equal to the bit (== takes -0 for +0)
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The derivative and both forms of the sparse Jacobian at a stirred state
// on each of `counts` threads, to the bits of one thread's
void check_derivative_on_threads(const Scene& scene, std::initializer_list<unsigned> counts) {
  const auto one = make_particle_system(scene, {.threads = 1});
  REQUIRE(one->threads() == 1);
  const std::vector<double> y = stirred_state(*one);
  std::vector<double> expected(y.size());
  one->derivative(0.0, y, expected);
  SparseMatrixCsr expected_J, expected_W;
  one->sparse_jacobian(0.0, y, expected_J);
  one->definite_sparse_jacobian(0.0, y, expected_W);
  for (const unsigned threads : counts) {
    INFO(threads << " threads");
    const auto many = make_particle_system(scene, {.threads = threads});
    REQUIRE(many->threads() == threads);
    std::vector<double> dydt(y.size(), -1.0);
    many->derivative(0.0, y, dydt);
    CHECK(same_bits(dydt, expected));  // the same sums in the same order
    // Each Jacobian entry's terms in the same order
    for (const bool definite : {false, true}) {
      INFO((definite ? "definite form" : "exact Jacobian"));
      SparseMatrixCsr J;
      if (definite)
        many->definite_sparse_jacobian(0.0, y, J);
      else
        many->sparse_jacobian(0.0, y, J);
      const SparseMatrixCsr& expected_of = definite ? expected_W : expected_J;
      CHECK(J.row_start == expected_of.row_start);
      CHECK(J.column == expected_of.column);
      CHECK(same_bits(J.value, expected_of.value));
    }
    // Energies and momenta are per state, not per thread
    CHECK(many->energy(y).total() == one->energy(y).total());
  }
}

}  // namespace

TEST_CASE("a thread team covers 0 to n once in contiguous blocks", "[unit][particles][threads]") {
  for (const unsigned threads : {1u, 2u, 3u, 5u}) {
    ThreadTeam team(threads);
    CHECK(team.size() == threads);
    for (const std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{1001}}) {
      std::vector<int> hits(n, 0);
      std::atomic<bool> empty_block{false};
      for (int repeat = 0; repeat < 50; ++repeat)
        team.run(n, [&](std::size_t begin, std::size_t end) {
          if (begin >= end && n > 0) empty_block = true;
          for (std::size_t i = begin; i < end; ++i) ++hits[i];
        });
      for (const int h : hits) CHECK(h == 50);
      CHECK_FALSE(empty_block.load());
    }
  }
}

// Waits until done() holds, for at most 10 s (a bound, not a timing)
template <class Done>
void wait_until(const Done& done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done() && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
}

TEST_CASE("a thread whose share is done takes the blocks left in a slower thread's share",
          "[unit][particles][threads]") {
  // The caller's share is [0, 800), 16 blocks of 50.  It stalls on its first
  // block (a core that runs slow) until the worker, done with [800, 1600),
  // has run one of the caller's blocks
  ThreadTeam team(2);
  const auto caller = std::this_thread::get_id();
  std::vector<int> hits(1600, 0);
  std::atomic<bool> worker_took_callers{false}, stalled{false};
  team.run(hits.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
    if (std::this_thread::get_id() != caller) {
      if (begin < 800) worker_took_callers = true;
    } else if (!stalled.exchange(true)) {
      wait_until([&] { return worker_took_callers.load(); });
    }
  });
  for (const int h : hits) CHECK(h == 1);
  CHECK(worker_took_callers.load());
}

TEST_CASE(
    "an exception in a block of the caller leaves run() after every block ran, and the "
    "team runs on",
    "[unit][particles][threads]") {
  ThreadTeam team(3);
  const auto caller = std::this_thread::get_id();
  std::vector<int> hits(300, 0);
  std::atomic<int> caller_blocks{0};
  // The workers' blocks wait until the caller has run one of its own, which
  // throws (a worker's task must not throw)
  const auto count_then_throw_on_caller = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
    if (std::this_thread::get_id() != caller) {
      wait_until([&] { return caller_blocks.load() > 0; });
      return;
    }
    if (caller_blocks++ == 0) throw std::runtime_error("caller's block");
  };
  CHECK_THROWS_AS(team.run(hits.size(), count_then_throw_on_caller), std::runtime_error);
  CHECK(caller_blocks.load() >= 1);
  for (const int h : hits) CHECK(h == 1);  // every block ran, none is running
  team.run(hits.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) ++hits[i];
  });
  for (const int h : hits) CHECK(h == 2);
}

TEST_CASE("the derivative on 2, 3 and 4 threads has the bits of 1 thread",
          "[unit][particles][threads]") {
  check_derivative_on_threads(hanging_cloth(48), {2u, 3u, 4u});
}

TEST_CASE(
    "a damped and an undamped cloth on 2 and 3 threads sum in one loop over the blocks to the "
    "bits of 1 thread, in 3D with gravity and in 2D without",
    "[unit][particles][threads]") {
  // Gravity, then the springs without dampers, then those with: each
  // particle's terms in that order; without gravity the undamped springs
  // set the forces.  Each cloth has a pinned corner: anchored springs with
  // and without dampers
  for (const bool three_d : {true, false}) {
    INFO((three_d ? "3D, gravity" : "2D, no gravity"));
    const std::string vec = three_d ? ", 0.0]" : "]";
    const Scene scene = read_scene_text(
        std::string(three_d ? "dimension = 3\n[gravity]\nacceleration = [0.0, -9.81, 0.0]\n"
                            : "dimension = 2\n") +
            "[[cloths]]\nrows = 48\ncolumns = 48\ncorner = [0.0, 0.0" + vec +
            "\nedge_u = [1.0, 0.0" + vec + "\nedge_v = [0.0, 1.0" + vec +
            "\nmass = 0.01\nstiffness = 5e4\nshear_stiffness = 2e4\ndamping = 0.5\n"
            "pinned = [[0, 0]]\n"
            "[[cloths]]\nrows = 12\ncolumns = 12\ncorner = [0.0, 1.5" +
            vec + "\nedge_u = [0.3, 0.0" + vec + "\nedge_v = [0.0, 0.3" + vec +
            "\nmass = 0.01\nstiffness = 1e3\ndamping = 0.0\npinned = [[0, 0]]\n",
        "two_cloths.toml");
    CHECK(make_particle_system(scene, {.threads = 1})->effects() ==
          (three_d ? std::vector<std::string>{"gravity", "springs", "dampers"}
                   : std::vector<std::string>{"springs", "dampers"}));
    check_derivative_on_threads(scene, {2u, 3u});
  }
}

TEST_CASE("a scene with collisions on 2 and 3 threads evaluates its derivative as on 1 thread",
          "[unit][particles][threads]") {
  // A damped 48 x 48 cloth of colliding particles over a floor, and an
  // undamped 12 x 12 one: the derivative runs on one thread (the contact
  // search does), the implicit methods' products on the team
  const Scene scene = read_scene_text(
      "dimension = 3\n[gravity]\nacceleration = [0.0, -9.81, 0.0]\n"
      "[collisions]\nstiffness = 1e4\n[[walls]]\npoint = [0.0, -0.01, 0.0]\n"
      "normal = [0.0, 1.0, 0.0]\n"
      "[[cloths]]\nrows = 48\ncolumns = 48\ncorner = [0.0, 0.0, 0.0]\n"
      "edge_u = [1.0, 0.0, 0.0]\nedge_v = [0.0, 0.0, 1.0]\nmass = 0.01\nradius = 0.012\n"
      "stiffness = 5e4\nshear_stiffness = 2e4\ndamping = 0.5\npinned = [[0, 0]]\n"
      "[[cloths]]\nrows = 12\ncolumns = 12\ncorner = [0.0, 0.5, 0.0]\n"
      "edge_u = [0.3, 0.0, 0.0]\nedge_v = [0.0, 0.0, 0.3]\nmass = 0.01\n"
      "stiffness = 1e3\ndamping = 0.0\n",
      "collisions.toml");
  CHECK(make_particle_system(scene, {.threads = 1})->effects() ==
        std::vector<std::string>{"gravity", "springs", "dampers", "collisions"});
  check_derivative_on_threads(scene, {2u, 3u});
}

TEST_CASE(
    "a scene whose springs join particles numbered far apart sums them in two passes, to the "
    "bits of 1 thread",
    "[unit][particles][threads]") {
  // 2500 particles on a line, each joined to its neighbour and to particle
  // 1031 a + 7 mod n: most springs cross between the blocks of 2 threads,
  // so the springs are summed per particle in two passes
  const std::size_t n = 2500;
  std::string text = "dimension = 2\n[gravity]\nacceleration = [0.0, -9.81]\n";
  for (std::size_t a = 0; a < n; ++a)
    text += "[[particles]]\nposition = [" + std::to_string(0.01 * static_cast<double>(a)) + ", " +
            std::to_string(0.1 * std::sin(static_cast<double>(a))) + "]\nmass = 0.01\n";
  for (std::size_t a = 0; a + 1 < n; ++a)
    for (const std::size_t b : {a + 1, (1031 * a + 7) % n})
      if (b != a)
        text += "[[springs]]\nbetween = [" + std::to_string(a) + ", " + std::to_string(b) +
                "]\nstiffness = 100.0\nrest_length = 0.02\ndamping = 0.1\n";
  check_derivative_on_threads(read_scene_text(text, "far.toml"), {2u, 3u});
}

namespace {

// Springs (a, b(a)) on n particles in a row, and the team's view of them
struct SpringRow {
  using Effect = SpringEffect<3, true>;
  std::size_t n;
  std::vector<Effect::PairSpring> pairs;
  std::vector<Effect::AnchoredSpring> anchored;
  Eigen::Matrix<double, 3, Eigen::Dynamic> x, v;
  SpringRow(std::size_t count, const std::function<std::uint32_t(std::uint32_t)>& partner)
      : n(count), x(3, static_cast<Eigen::Index>(count)), v(3, static_cast<Eigen::Index>(count)) {
    for (std::uint32_t a = 0; a < n; ++a) {
      x.col(a) = Eigen::Vector3d(std::sin(0.3 * a), std::cos(0.7 * a), 0.01 * a);
      v.col(a) = Eigen::Vector3d(std::cos(0.2 * a), 0.1, std::sin(0.9 * a));
      const std::uint32_t b = partner(a);
      if (b != a) pairs.push_back({a, b, 100.0 + a, 0.5, 0.3});
      if (a % 97 == 0) anchored.push_back({Eigen::Vector3d(0.0, 1.0, 0.0), a, 50.0, 0.2, 0.1});
    }
  }
  std::vector<double> forces(const Effect& effect) const {
    std::vector<double> f(3 * n);
    effect.set_forces(ConstPointsView<3>(x.data(), 3, x.cols()),
                      ConstPointsView<3>(v.data(), 3, v.cols()),
                      PointsView<3>(f.data(), 3, x.cols()));
    return f;
  }
};

ThreadBlocks blocks_of(ThreadTeam& team, std::size_t n) {
  ThreadBlocks blocks{&team, {}};
  const unsigned count = team.size() * ThreadBlocks::blocks_per_thread;
  for (unsigned i = 0; i <= count; ++i)
    blocks.start.push_back(static_cast<std::uint32_t>(ThreadTeam::share_begin(n, count, i)));
  return blocks;
}

}  // namespace

TEST_CASE(
    "springs sum by blocks of particles where few cross between blocks, else in two passes, "
    "to the bits of one thread either way",
    "[unit][particles][threads]") {
  ThreadTeam team(2);
  const ThreadBlocks none;
  const std::size_t n = 3000;
  // Neighbours (a, a + 1) and (a, a + 40): a few springs cross each of the
  // three boundaries.  Far partners (a, 1031 a mod n): most cross.
  for (const bool near : {true, false}) {
    INFO((near ? "near partners" : "far partners"));
    const SpringRow row(n, [&](std::uint32_t a) {
      if (near)
        return a % 2 == 0 ? std::min<std::uint32_t>(a + 1, n - 1)
                          : std::min<std::uint32_t>(a + 40, n - 1);
      return static_cast<std::uint32_t>((1031u * a + 7u) % n);
    });
    const ThreadBlocks blocks = blocks_of(team, n);
    const SpringRow::Effect one(row.pairs, row.anchored, n, none),
        many(row.pairs, row.anchored, n, blocks);
    CHECK(many.sums_by_block() == near);
    const std::vector<double> expected = row.forces(one);
    CHECK(same_bits(row.forces(many), expected));
    if (!near) continue;
    // Block by block, each block's particles get their one-thread sums
    std::vector<double> f(3 * n, -1.0);
    for (std::size_t i = 0; i < blocks.count(); ++i)
      many.block_forces(i, true, ConstPointsView<3>(row.x.data(), 3, row.x.cols()),
                        ConstPointsView<3>(row.v.data(), 3, row.v.cols()),
                        PointsView<3>(f.data(), 3, row.x.cols()));
    CHECK(same_bits(f, expected));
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
    CHECK(same_bits(y1, y2));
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
