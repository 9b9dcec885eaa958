#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "systems/particles/collision.hpp"
#include "systems/particles/damper.hpp"
#include "systems/particles/gravity.hpp"
#include "systems/particles/spring.hpp"
#include "systems/particles/state_views.hpp"

using namespace stepwise::particles;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("the state views read y = (positions, velocities) particle by particle",
          "[unit][particles]") {
  // Two particles in 2D: y = [p_0, p_1, v_0, v_1]
  std::vector<double> y{1, 2, 3, 4, 5, 6, 7, 8};
  const std::span<const double> c(y);
  CHECK(free_particle_count<2>(c) == 2);
  CHECK(positions<2>(c).col(1) == Eigen::Vector2d(3, 4));
  CHECK(velocities<2>(c).col(0) == Eigen::Vector2d(5, 6));
  velocities<2>(std::span<double>(y)).col(1) = Eigen::Vector2d(-1, -2);
  CHECK(y[6] == -1);
  CHECK(y[7] == -2);
}

TEST_CASE("a stretched spring pulls a towards b with k (L - l_ab), and f_b = -f_a",
          "[unit][particles]") {
  // L = 5 (3-4-5 triangle), l_ab = 2, k = 10: |f_a| = 30 along d = (0.6, 0.8)
  std::vector<double> y{0, 0, 3, 4, 0, 0, 0, 0};
  std::vector<double> force(4, 0.0);
  const ConstPointsView<2> x = positions<2>(std::span<const double>(y));
  PointsView<2> f(force.data(), 2, 2);
  add_spring<2>(0, 1, 10.0, 2.0, x, f);
  CHECK_THAT(f(0, 0), WithinRel(18.0, 1e-15));
  CHECK_THAT(f(1, 0), WithinRel(24.0, 1e-15));
  CHECK(f.col(1) == -f.col(0));
}

TEST_CASE("a damper resists only the relative velocity along the spring", "[unit][particles]") {
  // d = e_x; v_b - v_a = (2, 5): only the 2 along d counts, f_a = c 2 e_x
  const Separation<2> s = separation<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
  const Eigen::Vector2d f_a = damper_force<2>(s, Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 5), 0.5);
  CHECK_THAT(f_a.x(), WithinRel(1.0, 1e-15));
  CHECK(f_a.y() == 0.0);
}

TEST_CASE("penalty collision pushes overlapping spheres apart with k_c z and nothing when apart",
          "[unit][particles]") {
  // r_a + r_b = 1, L = 0.75: z = -0.25, f_a = k_c z d = -25 e_x (pushes a away from b)
  const Separation<2> s = separation<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(0.75, 0));
  CHECK_THAT(collision_force<2>(s, 0.5, 0.5, 100.0).x(), WithinRel(-25.0, 1e-15));
  const Separation<2> apart = separation<2>(Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 0));
  CHECK(collision_force<2>(apart, 0.5, 0.5, 100.0) == Eigen::Vector2d::Zero());
  // A wall y >= 0 and a ball of radius 0.5 at height 0.25: z = -0.25, f = -k_c z n = 25 e_y
  const double z = wall_penetration<2>(Eigen::Vector2d(3, 0.25), 0.5, Eigen::Vector2d(0, 0),
                                       Eigen::Vector2d(0, 1));
  CHECK_THAT(wall_force<2>(z, Eigen::Vector2d(0, 1), 100.0).y(), WithinRel(25.0, 1e-15));
}

TEST_CASE("coincident points give zero, finite forces and Jacobian (the documented rule)",
          "[unit][particles]") {
  // d is undefined at L = 0; the rule divides by max(L, 1e-100), so d = 0 there
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  const Separation<3> s = separation<3>(p, p);
  CHECK(s.d == Eigen::Vector3d::Zero());
  CHECK(spring_force<3>(s, 100.0, 1.0) == Eigen::Vector3d::Zero());
  CHECK(damper_force<3>(s, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), 2.0) ==
        Eigen::Vector3d::Zero());
  CHECK(collision_force<3>(s, 0.5, 0.5, 1e4) == Eigen::Vector3d::Zero());
  CHECK(spring_stiffness<3>(s, 100.0, 1.0) == Eigen::Matrix3d::Zero());
  CHECK(damper_position_gain<3>(s, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), 2.0).allFinite());
  // Zero rest length at coincidence and nearly coincident points stay finite too
  CHECK(spring_force<3>(s, 100.0, 0.0).allFinite());
  const Separation<3> near = separation<3>(p, p + Eigen::Vector3d(1e-200, 0, 0));
  CHECK(spring_force<3>(near, 100.0, 1.0).allFinite());
  CHECK(spring_stiffness<3>(near, 100.0, 1.0).allFinite());
}

TEST_CASE("gravity's force is m g and its potential -m g . p", "[unit][particles]") {
  const Eigen::Vector2d g(0.0, -9.8);
  CHECK(gravity_force<2>(2.0, g) == Eigen::Vector2d(0.0, -19.6));
  CHECK_THAT(gravity_energy<2>(2.0, g, Eigen::Vector2d(5.0, 3.0)), WithinRel(58.8, 1e-15));
}

TEST_CASE("the fused spring-damper kernel is the spring plus its damper", "[unit][particles]") {
  // add_damped_spring, which the spring effect runs, adds k (L - l_ab) d + c ((v_b - v_a) . d) d
  std::vector<double> y{0.1, -0.2, 1.3, 0.9, 0.5, -1.5, -0.7, 2.5};  // x_0, x_1, v_0, v_1
  const ConstPointsView<2> x = positions<2>(std::span<const double>(y));
  const ConstPointsView<2> v = velocities<2>(std::span<const double>(y));
  std::vector<double> fused(4, 0.0), separate(4, 0.0);
  PointsView<2> f_fused(fused.data(), 2, 2), f_separate(separate.data(), 2, 2);
  add_damped_spring<2>(0, 1, 40.0, 0.8, 0.3, x, v, f_fused);
  add_spring<2>(0, 1, 40.0, 0.8, x, f_separate);
  add_damper<2>(0, 1, 0.3, x, v, f_separate);
  for (int i = 0; i < 4; ++i) CHECK_THAT(fused[i], WithinRel(separate[i], 1e-14));
  CHECK(f_fused.col(1) == -f_fused.col(0));
}

TEST_CASE("the collision effect's contact force is the penalty collision force", "[unit][particles]") {
  // contact_force(s, z, k_c), which the collision effect runs on each contact the
  // broad phase finds, equals collision_force for the same overlapping pair
  const Separation<3> s = separation<3>(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0.4, 0.0));
  const double z = penetration(s.L, 0.4, 0.35);  // 0.5 - 0.75 < 0
  CHECK(contact_force<3>(s, z, 1e3) == collision_force<3>(s, 0.4, 0.35, 1e3));
  CHECK_THAT(contact_force<3>(s, z, 1e3).norm(), WithinRel(250.0, 1e-14));
}
