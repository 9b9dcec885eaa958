#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "systems/particles/particle_system.hpp"

using namespace stepwise;
using namespace stepwise::particles;

namespace {

// A random scene with every effect: free and pinned particles, springs with and
// without dampers (some to pinned anchors), overlapping spheres and walls, gravity.
Scene random_scene(int dimension, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.5, 2.0);
  Scene scene;
  scene.dimension = dimension;
  scene.gravity = Eigen::Vector3d(0.0, -9.8, 0.0);
  scene.collision_stiffness = 300.0;
  const std::size_t n = 24;
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSpec p;
    for (int k = 0; k < dimension; ++k) {
      p.position[k] = 1.5 * unit(random);
      p.velocity[k] = unit(random);
    }
    p.mass = positive(random);
    p.radius = 0.25 * positive(random);
    p.pinned = i % 7 == 3;
    scene.particles.push_back(p);
  }
  for (std::size_t s = 0; s < 40; ++s) {
    const std::size_t a = random() % n, b = (a + 1 + random() % (n - 1)) % n;
    const double l_ab = (scene.particles[b].position - scene.particles[a].position).norm();
    scene.springs.push_back({a, b, 50.0 * positive(random), l_ab * positive(random),
                             s % 2 ? 0.0 : positive(random)});
  }
  scene.walls.push_back({Eigen::Vector3d(0.0, -1.2, 0.0), Eigen::Vector3d::UnitY()});
  scene.walls.push_back({Eigen::Vector3d(1.2, 0.0, 0.0), -Eigen::Vector3d::UnitX()});
  return scene;
}

}  // namespace

TEST_CASE("the analytic sparse Jacobian matches central differences on random scenes",
          "[numeric][particles][jacobian]") {
  // J_ij ~ (f_i(y + h e_j) - f_i(y - h e_j)) / (2 h) with error h^2/6 |f'''| + eps |f| / h;
  // at h = 1e-6 both terms are below 1e-7 of the largest entry here
  const int dimension = GENERATE(2, 3);
  const std::uint64_t seed = GENERATE(1, 2, 3);
  const auto system = make_particle_system(random_scene(dimension, seed));
  const std::size_t n = system->dimension();
  std::vector<double> y(n);
  system->initial_state(y);

  SparseMatrixCsr J;
  system->sparse_jacobian(0.0, y, J);
  REQUIRE(J.rows == n);
  REQUIRE(J.row_start.size() == n + 1);
  std::vector<double> analytic(n * n, 0.0);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t k = J.row_start[r]; k < J.row_start[r + 1]; ++k) {
      if (k > J.row_start[r]) CHECK(J.column[k - 1] < J.column[k]);  // sorted, no repeats
      analytic[r * n + J.column[k]] = J.value[k];
    }
  // Every row holds its diagonal, zero or not (implicit solvers form I - g J in place)
  for (std::size_t r = 0; r < n; ++r)
    CHECK(std::binary_search(J.column.begin() + static_cast<std::ptrdiff_t>(J.row_start[r]),
                             J.column.begin() + static_cast<std::ptrdiff_t>(J.row_start[r + 1]),
                             r));
  // The dense Jacobian of the interface is the same matrix
  std::vector<double> dense(n * n);
  system->jacobian(0.0, y, dense);
  CHECK(dense == analytic);

  std::vector<double> numeric(n * n), y_plus = y, y_minus = y, f_plus(n), f_minus(n);
  const double h = 1e-6;
  for (std::size_t j = 0; j < n; ++j) {
    y_plus[j] = y[j] + h;
    y_minus[j] = y[j] - h;
    system->derivative(0.0, y_plus, f_plus);
    system->derivative(0.0, y_minus, f_minus);
    for (std::size_t i = 0; i < n; ++i) numeric[i * n + j] = (f_plus[i] - f_minus[i]) / (2 * h);
    y_plus[j] = y_minus[j] = y[j];
  }
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < n * n; ++i) {
    largest = std::max(largest, std::abs(analytic[i]));
    difference = std::max(difference, std::abs(analytic[i] - numeric[i]));
  }
  INFO("dimension " << dimension << ", seed " << seed << ": largest " << largest
                    << ", difference " << difference);
  CHECK(largest > 10.0);
  CHECK(difference <= 1e-7 * largest);
  // The scene has contacts, so the collision blocks were checked too
  CHECK(system->energy(y).collision > 0.0);
}

TEST_CASE("a Jacobian filled into the last pattern has the bits of a fresh assembly",
          "[unit][particles][jacobian]") {
  // The system keeps the places of the last assembly and, while the effects'
  // blocks fall at the same places (springs; the same contacts), adds the
  // values into their slots in the same order: J must not depend on which
  // path built it.  New velocities keep the contacts; a move of the
  // positions changes them, and the pattern with them.
  const int dimension = GENERATE(2, 3);
  const Scene scene = random_scene(dimension, 4);
  const auto reused = make_particle_system(scene);
  const std::size_t n = reused->dimension(), half = reused->second_order_size();
  std::vector<double> y(n);
  reused->initial_state(y);
  SparseMatrixCsr J_first, J_reused, J_fresh;
  reused->sparse_jacobian(0.0, y, J_first);
  const auto same = [](const SparseMatrixCsr& a, const SparseMatrixCsr& b) {
    return a.rows == b.rows && a.row_start == b.row_start && a.column == b.column &&
           a.value == b.value;
  };
  for (const bool move_positions : {false, true}) {
    for (std::size_t i = move_positions ? 0 : half; i < n; ++i)
      y[i] += 0.3 * std::sin(1.7 * static_cast<double>(i));
    reused->sparse_jacobian(0.0, y, J_reused);
    make_particle_system(scene)->sparse_jacobian(0.0, y, J_fresh);
    INFO("positions moved: " << move_positions);
    CHECK(same(J_reused, J_fresh));
    CHECK(J_reused.value != J_first.value);
  }
  // The move changed the contacts, so the second comparison was of a new pattern
  CHECK(J_reused.column != J_first.column);
}

namespace {

// M S = M - c Av_f - c^2 Ax_f with Av_f, Ax_f the force blocks (J's lower
// rows times the masses): the velocity system of the implicit methods,
// times the masses, dense
Eigen::MatrixXd mass_velocity_system(const SparseMatrixCsr& J, const std::vector<double>& masses,
                                     int D, double c) {
  const std::size_t m = J.rows / 2;
  Eigen::MatrixXd MS =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  for (std::size_t r = m; r < J.rows; ++r) {
    const double mass = masses[(r - m) / static_cast<std::size_t>(D)];
    MS(static_cast<Eigen::Index>(r - m), static_cast<Eigen::Index>(r - m)) += mass;
    for (std::size_t k = J.row_start[r]; k < J.row_start[r + 1]; ++k) {
      const std::size_t j = J.column[k];
      const double weight = j < m ? -c * c : -c;
      MS(static_cast<Eigen::Index>(r - m), static_cast<Eigen::Index>(j < m ? j : j - m)) +=
          weight * mass * J.value[k];
    }
  }
  return MS;
}

}  // namespace

TEST_CASE("the definite Jacobian keeps J's pattern and makes the velocity system definite",
          "[numeric][particles][jacobian]") {
  // The random scenes have compressed springs (rest lengths up to twice the
  // distance), dampers and contacts.  With the exact J, M S = M - c C - c^2 K
  // is indefinite at large c: a compressed spring's stiffness across its
  // direction, k (1 - l/L) < 0, and the dampers' position gains (not
  // symmetric).  With the definite form W, -K and -C are sums of
  // k d d^T, k (1 - l/L)(I - d d^T) with l < L, and c d d^T (positive
  // semidefinite), so M S_W is symmetric with eigenvalues >= the least mass.
  const int dimension = GENERATE(2, 3);
  const std::uint64_t seed = GENERATE(1, 2, 3);
  const Scene scene = random_scene(dimension, seed);
  const auto system = make_particle_system(scene);
  REQUIRE(system->has_definite_jacobian());
  std::vector<double> y(system->dimension()), masses;
  system->initial_state(y);
  for (const ParticleSpec& p : scene.particles)
    if (!p.pinned) masses.push_back(p.mass);
  const double least_mass = *std::min_element(masses.begin(), masses.end());

  SparseMatrixCsr J, W;
  system->sparse_jacobian(0.0, y, J);
  system->definite_sparse_jacobian(0.0, y, W);
  CHECK(W.row_start == J.row_start);
  CHECK(W.column == J.column);
  bool exact_indefinite = false;
  for (const double c : {1e-2, 1.0, 100.0}) {
    const Eigen::MatrixXd exact = mass_velocity_system(J, masses, dimension, c);
    const Eigen::MatrixXd definite = mass_velocity_system(W, masses, dimension, c);
    INFO("dimension " << dimension << ", seed " << seed << ", c " << c);
    CHECK((definite - definite.transpose()).cwiseAbs().maxCoeff() <=
          1e-13 * definite.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> of_definite(
        0.5 * (definite + definite.transpose()));
    // The eigensolver's error is about n eps |M S|
    const double slack = 1e-13 * static_cast<double>(definite.rows()) * definite.norm();
    CHECK(of_definite.eigenvalues().minCoeff() >= least_mass - slack);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> of_exact(0.5 *
                                                                  (exact + exact.transpose()));
    if (of_exact.eigenvalues().minCoeff() < 0.0) exact_indefinite = true;
  }
  CHECK(exact_indefinite);  // the scenes do test the difference
}

TEST_CASE("the definite Jacobian is the exact one where springs are stretched and undamped",
          "[numeric][particles][jacobian]") {
  // No compressed spring, no damper, no contact: nothing to drop
  Scene scene = random_scene(3, 4);
  for (SpringSpec& s : scene.springs) {
    s.l_ab = 0.5 * (scene.particles[s.b].position - scene.particles[s.a].position).norm();
    s.c = 0.0;
  }
  for (ParticleSpec& p : scene.particles) p.radius = 1e-3;
  scene.walls.clear();
  const auto system = make_particle_system(scene);
  std::vector<double> y(system->dimension());
  system->initial_state(y);
  SparseMatrixCsr J, W;
  system->sparse_jacobian(0.0, y, J);
  system->definite_sparse_jacobian(0.0, y, W);
  CHECK(W.column == J.column);
  CHECK(W.value == J.value);
}

TEST_CASE("the definite Jacobian keeps a compressed spring's stiffness along it",
          "[numeric][particles][jacobian]") {
  // One free particle of 2 kg at (1, 0), a spring of k = 10 N/m and rest
  // length 2 m to a pinned one at the origin (compressed to half), in 2D.
  // K = k [(1 - l/L) I + (l/L) d d^T] = diag(10, -10) with d = (1, 0), so
  // the exact da/dx = -K/m = diag(-5, 5); the definite form keeps k d d^T
  // along d and drops the cross term: diag(-5, 0).
  Scene scene;
  scene.dimension = 2;
  scene.particles.resize(2);
  scene.particles[0].pinned = true;
  scene.particles[1].position = Eigen::Vector3d(1.0, 0.0, 0.0);
  scene.particles[1].mass = 2.0;
  scene.springs.push_back({0, 1, 10.0, 2.0, 0.0});
  const auto system = make_particle_system(scene);
  REQUIRE(system->dimension() == 4);
  std::vector<double> y(4), exact(16), definite(16);
  system->initial_state(y);
  system->jacobian(0.0, y, exact);
  SparseMatrixCsr W;
  system->definite_sparse_jacobian(0.0, y, W);
  for (std::size_t r = 0; r < W.rows; ++r)
    for (std::size_t k = W.row_start[r]; k < W.row_start[r + 1]; ++k)
      definite[r * 4 + W.column[k]] += W.value[k];
  // Rows 2, 3 are the acceleration; columns 0, 1 the position
  CHECK(exact[2 * 4 + 0] == Approx(-5.0));
  CHECK(exact[3 * 4 + 1] == Approx(5.0));
  CHECK(definite[2 * 4 + 0] == Approx(-5.0));
  CHECK(definite[3 * 4 + 1] == 0.0);
  CHECK(definite[2 * 4 + 1] == 0.0);
  CHECK(definite[3 * 4 + 0] == 0.0);
  // x' = v is kept
  CHECK(definite[0 * 4 + 2] == 1.0);
  CHECK(definite[1 * 4 + 3] == 1.0);
}
