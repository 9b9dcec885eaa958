#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/order_fit.hpp"
#include "experiments/request.hpp"
#include "experiments/step_limit.hpp"
#include "integrators/registry.hpp"
#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene_reader.hpp"

using namespace stepwise;

// The hard cases of experiments/scenes/ at dt = 1e-3 s, where forward Euler
// diverges.  What stable means here:
//  - the run finishes with finite states;
//  - the total energy never rises above its start by more than 1% of the
//    energy scale, the largest kinetic energy of a reference run (the energy
//    the scene sets in motion): gravity and springs exchange energy, a
//    stable method must not create it;
//  - on scenes without impacts the positions converge to a reference solve
//    (CVODE BDF at rtol 1e-10, atol 1e-12) at the method's order: the gap
//    at dt = 1e-3 is below 5 cm and halving dt divides it by about 2^p.
// Impacts are not compared position by position: an implicit step much
// longer than the contact (here 1.5e-4 s) damps the impact, a known and
// wanted property that changes where the balls go.

namespace {

std::unique_ptr<particles::ParticleSystem> load(const std::string& scene) {
  const std::filesystem::path path =
      std::filesystem::path(STEPWISE_SOURCE_DIR) / "experiments" / "scenes" / (scene + ".toml");
  return particles::make_particle_system(particles::read_scene_file(path));
}

struct Run {
  SolveResult result;
  std::vector<double> y;
  double worst_energy_rise = 0.0;  // max_t E(t) - E(0)
  double largest_kinetic = 0.0;
};

// `method` to T: at a fixed dt, or adaptive with rtol (atol = 1e-3 rtol)
Run run(const particles::ParticleSystem& system, const std::string& method, double T,
        double dt_or_rtol) {
  Run out;
  out.y.resize(system.dimension());
  system.initial_state(out.y);
  const double E0 = system.energy(out.y).total();
  SolveOptions options;
  if (!find_method(method).info.takes_dt()) {
    options.rtol = dt_or_rtol;
    options.atol = 1e-3 * dt_or_rtol;
  } else {
    options.dt = dt_or_rtol;
  }
  out.result = make_method(method)->integrate(
      system, 0.0, T, out.y, options, [&](double, std::span<const double> y) {
        const particles::Energy E = system.energy(y);
        out.worst_energy_rise = std::max(out.worst_energy_rise, E.total() - E0);
        out.largest_kinetic = std::max(out.largest_kinetic, E.kinetic);
      });
  return out;
}

double position_gap(const particles::ParticleSystem& system, const std::vector<double>& a,
                    const std::vector<double>& b) {
  double gap = 0.0;
  for (std::size_t i = 0; i < system.second_order_size(); ++i)
    gap = std::max(gap, std::abs(a[i] - b[i]));
  return gap;
}

}  // namespace

TEST_CASE("forward Euler diverges on the hard cases at dt = 1e-3, reported with its time",
          "[numeric][stiff]") {
  const std::string scene = GENERATE("stiff_chain", "heavy_damping", "mass_ratio");
  const Run euler = run(*load(scene), "euler", 0.5, 1e-3);
  INFO(scene << ": " << euler.result.message);
  CHECK(euler.result.status == SolveStatus::diverged);
  CHECK(euler.result.t_reached < 0.5);
  CHECK(euler.result.message.find("diverged at t = ") != std::string::npos);
}

TEST_CASE("implicit and stiff solvers stay stable and converge on the hard cases at dt = 1e-3",
          "[numeric][stiff]") {
  const std::string scene = GENERATE("stiff_chain", "heavy_damping", "mass_ratio");
  const std::string method = GENERATE("backward-euler", "linearized-backward-euler", "trapezoidal",
                                      "implicit-midpoint", "cvode:bdf", "gsl:msbdf", "gsl:bsimp");
  // GSL's bsimp fails on the 1e4 mass ratio within its first steps
  // (gsl_odeiv2_evolve_apply returns GSL_FAILURE at t = 6e-9): a limit of
  // that method, shown by `stepwise simulate experiments/scenes/mass_ratio.toml
  // --method gsl:bsimp --rtol 1e-6 --atol 1e-9 --until 0.001`
  if (scene == "mass_ratio" && method == "gsl:bsimp") return;
  const auto system = load(scene);
  const double T = 0.5;
  const Run reference = run(*system, "cvode:bdf", T, 1e-10);
  REQUIRE(reference.result.status == SolveStatus::ok);

  const MethodInfo& info = find_method(method).info;
  const Run r = run(*system, method, T, info.takes_dt() ? 1e-3 : 1e-6);
  INFO(scene << " / " << method << ": " << r.result.message);
  REQUIRE(r.result.status == SolveStatus::ok);
  for (double v : r.y) REQUIRE(std::isfinite(v));
  INFO("energy rise " << r.worst_energy_rise << " J of scale " << reference.largest_kinetic
                      << " J");
  CHECK(r.worst_energy_rise <= 0.01 * reference.largest_kinetic);

  const double gap = position_gap(*system, r.y, reference.y);
  INFO("position gap to the reference " << gap << " m");
  if (!info.takes_dt()) {
    CHECK(gap <= 1e-3);  // rtol 1e-6 on states of order 1 m, accumulated over the run
  } else {
    CHECK(gap <= 0.05);
    // The trapezoidal and midpoint rules do not damp stiff modes (|R| -> 1):
    // on the mass ratio scene the beads' fast vibration, unresolved at
    // w dt ~ 6, keeps a gap of fixed size (1.3 mm) that halving dt does
    // not shrink; the order shows only where w dt is small.
    if (scene == "mass_ratio" && info.order == 2) return;
    const Run half = run(*system, method, T, 0.5e-3);
    REQUIRE(half.result.status == SolveStatus::ok);
    const double ratio = gap / position_gap(*system, half.y, reference.y);
    INFO("gap ratio for dt / 2: " << ratio << " (order " << info.order << ")");
    CHECK(ratio >= 0.8 * std::pow(2.0, info.order));
  }
}

TEST_CASE("implicit solvers stay finite and do not gain energy through a stiff impact",
          "[numeric][stiff]") {
  // A fast ball into a stack with k_c = 1e7 N/m.  The linearized backward
  // Euler and the trapezoidal and midpoint rules are left out of the energy
  // check: a contact that begins inside a step is not in the Jacobian they
  // start from (linearized) or rings undamped (R -> -1 for the two others),
  // and they can gain energy there; they must still stay finite.
  const std::string method = GENERATE("backward-euler", "linearized-backward-euler", "trapezoidal",
                                      "implicit-midpoint", "cvode:bdf", "gsl:msbdf", "gsl:bsimp");
  const auto system = load("stiff_collision");
  const Run reference = run(*system, "cvode:bdf", 0.2, 1e-10);
  const MethodInfo& info = find_method(method).info;
  const Run r = run(*system, method, 0.2, info.takes_dt() ? 1e-3 : 1e-6);
  INFO(method << ": " << r.result.message << "; energy rise " << r.worst_energy_rise << " J");
  REQUIRE(r.result.status == SolveStatus::ok);
  for (double v : r.y) REQUIRE(std::isfinite(v));
  if (method == "backward-euler" || !info.takes_dt())
    CHECK(r.worst_energy_rise <= 0.01 * reference.largest_kinetic);
}

TEST_CASE("on the stiff cloth the velocity system's BiCGSTAB takes the sparse LU's steps",
          "[numeric][linear][hard]") {
  // Linearized backward Euler, 5 steps of 1e-2 s on the 32 x 32 stiff cloth
  // (6132 states), its velocity system S dv = r solved by BiCGSTAB to
  // |S dv - r|_2 <= 1e-12 |r|_2 and by the sparse LU.  The Krylov error is
  // |dv error|_2 <= cond_2(S) 1e-12 |dv|_2; on the stretched cloth cond(S) ~
  // 1 + (w_max h)^2 ~ 3600 (w_max ~ 6000 1/s), |dv|_2 <= sqrt(3066) x 1 m/s,
  // and positions move by h dv: under 1e-2 x 3600e-12 x 55 = 2e-9 m per
  // step.  Measured: 1e-14 m after five steps; 1e-9 m is checked.
  const auto cloth = load("stiff_cloth");
  std::vector<std::vector<double>> finals;
  // The LU first; "" is the default above 1000 states, the multigrid
  for (const char* preconditioner : {"lu", "", "jacobi"}) {
    std::vector<double> y(cloth->dimension());
    cloth->initial_state(y);
    SolveOptions options;
    options.dt = 1e-2;
    if (std::string(preconditioner) == "lu") {
      options.settings["linear_solver"] = "sparse";
    } else if (*preconditioner) {
      options.settings["linear_solver"] = "iterative";
      options.settings["preconditioner"] = preconditioner;
    }
    const SolveResult r =
        make_method("linearized-backward-euler")->integrate(*cloth, 0.0, 0.05, y, options);
    REQUIRE(r.status == SolveStatus::ok);
    const std::string& used = r.statistics.jacobian_source;
    INFO(used);
    if (std::string(preconditioner) == "lu") {
      CHECK(used == "analytic (sparse LU, velocity system)");
    } else {
      CHECK(used.find("velocity system") != std::string::npos);
      CHECK(used.find("fallback") == std::string::npos);
    }
    if (!*preconditioner) {
      // The multigrid keeps BiCGSTAB near 12 iterations per solve at this size
      CHECK(used.find("BiCGSTAB, multigrid") != std::string::npos);
      const std::uint64_t iterations = std::stoull(used.substr(used.find(": ") + 2));
      CHECK(iterations <= 20 * r.statistics.linear_solves);
    }
    finals.push_back(y);
  }
  for (std::size_t k = 1; k < finals.size(); ++k)
    CHECK(position_gap(*cloth, finals[k], finals[0]) <= 1e-9);
}

TEST_CASE("on the falling stiff cloth the multigrid's iterations stay low",
          "[numeric][linear][hard]") {
  // Ten linearized backward Euler steps of 1e-2 s on the 32 x 32 stiff
  // cloth: as it falls and stretches, its velocity system couples each
  // particle's components more strongly (a slanted spring's k d d^T), and
  // the multigrid's block-Jacobi smoother relaxes them together.  Measured
  // 13.7 BiCGSTAB iterations a solve; with a point-Jacobi smoother the same
  // multigrid took 25.1 (stiff_scale_benchmark's 32 x 32 case before the
  // blocks), so 18 is checked
  const auto cloth = load("stiff_cloth");
  std::vector<double> y(cloth->dimension());
  cloth->initial_state(y);
  SolveOptions options;
  options.dt = 1e-2;
  const SolveResult r =
      make_method("linearized-backward-euler")->integrate(*cloth, 0.0, 0.1, y, options);
  REQUIRE(r.status == SolveStatus::ok);
  const std::string& used = r.statistics.jacobian_source;
  INFO(used);
  REQUIRE(used.find("BiCGSTAB, multigrid") != std::string::npos);
  REQUIRE(r.statistics.linear_solves == 10);
  CHECK(std::stoull(used.substr(used.find(": ") + 2)) <= 18 * r.statistics.linear_solves);
}

TEST_CASE(
    "the stiff chain at dt = 1e-2 completes with every implicit method: failed steps are split",
    "[numeric][hard]") {
  // At dt = 1e-2 (omega dt ~ 10 on the chain's fastest mode) Newton fails on
  // some steps of the trapezoidal and midpoint rules and of the fully implicit
  // tables; each is retried as two halves (and so on) and the run keeps its
  // grid: 200 steps to t = 2, ending ok with a finite state
  const auto chain = load("stiff_chain");
  std::vector<std::string> methods = {"backward-euler", "trapezoidal", "implicit-midpoint",
                                      "linearized-backward-euler"};
  for (const char* file :
       {"table:radau2a2", "table:gauss2", "table:sdirk2", "table:lobatto3c2", "table:bdf2"})
    methods.push_back(method_by_name(file).info.name);
  std::uint64_t splits = 0;
  for (const std::string& method : methods) {
    INFO(method);
    const Run r = run(*chain, method, 2.0, 1e-2);
    CHECK(r.result.status == SolveStatus::ok);
    CHECK(r.result.statistics.steps == 200);
    CHECK(r.result.t_reached == 2.0);
    for (const double x : r.y) CHECK(std::isfinite(x));
    splits += r.result.statistics.split_steps;
  }
  CHECK(splits > 0);  // the case does need the splitting
}

TEST_CASE(
    "with the definite Jacobian, linearized backward Euler at dt = 1e-2 stays stable "
    "on the k = 5e6 cloth, where the exact Jacobian's run gains energy",
    "[numeric][hard][definite]") {
  // dt = 1e-2 is about 300 times the explicit limit.  Springs compressed by
  // the swing give J real eigenvalues lambda > 0, where the step's factor
  // 1 / (1 - h lambda) exceeds the true growth e^(h lambda) without bound
  // near h lambda = 1.  The definite form W (no compressed stiffness across
  // a spring, no damper position gains) has none: on y' = J y the W-method
  // steps by I + h (I - h W)^-1 J, which damps the modes W keeps and takes
  // the dropped buckling term explicitly, growing it by about 1 + h sqrt(mu)
  // (mu its stiffness over the mass) <= e^(h sqrt(mu)), the true growth.
  // Stable is step_limit.hpp's measure: no divergence, no failure, energy
  // below E(0) + 10 S(0) over the 0.2 s of the sweep.
  const auto cloth = load("stiff_cloth_5e6");
  std::vector<double> y0(cloth->dimension());
  cloth->initial_state(y0);
  CHECK(instability(*cloth, y0, "linearized-backward-euler", 1e-2, 0.2) == "energy grew");
  CHECK(instability(*cloth, y0, "linearized-backward-euler", 1e-2, 0.2,
                    {{"jacobian", "definite"}}) == "");
}

TEST_CASE(
    "the definite velocity system is factored by Cholesky, and its steps are "
    "CG's on the same system",
    "[numeric][linear][hard][definite]") {
  // Five steps of 1e-2 s on the k = 5e6 cloth with jacobian = definite: the
  // default sparse kind factors the symmetric positive definite velocity
  // system by Cholesky; CG with the multigrid solves the same system
  // to |S dv - r| <= 1e-12 |r|.  cond(S) <= 1 + (w_max h)^2 ~ 4e5
  // (w_max ~ 63000 1/s), |dv|_2 <= sqrt(3066) x 1 m/s ~ 55 m/s (each
  // velocity changes by under 1 m/s a step), so the positions differ by
  // under 1e-2 x 4e5 x 1e-12 x 55 ~ 2e-10 m a step.
  const auto cloth = load("stiff_cloth_5e6");
  std::vector<std::vector<double>> finals;
  for (const char* linear_solver : {"sparse", "iterative"}) {
    std::vector<double> y(cloth->dimension());
    cloth->initial_state(y);
    SolveOptions options;
    options.dt = 1e-2;
    options.settings = {{"jacobian", "definite"}, {"linear_solver", linear_solver}};
    const SolveResult r =
        make_method("linearized-backward-euler")->integrate(*cloth, 0.0, 0.05, y, options);
    REQUIRE(r.status == SolveStatus::ok);
    const std::string& used = r.statistics.jacobian_source;
    INFO(used);
    if (std::string(linear_solver) == "sparse")
      CHECK(used == "analytic, definite form (sparse Cholesky, velocity system)");
    else
      CHECK(used.starts_with("analytic, definite form (CG, multigrid, velocity system: "));
    CHECK(used.find("fallback") == std::string::npos);
    finals.push_back(y);
  }
  CHECK(position_gap(*cloth, finals[1], finals[0]) <= 5 * 2e-10);
}

TEST_CASE("linearized backward Euler with the definite Jacobian is of order 1",
          "[numeric][order][definite]") {
  // A W-method: y1 = y0 + h (I - h W)^-1 f(y0) = y0 + h f(y0) + O(h^2) for
  // any bounded W, so the global error at fixed T falls as dt^1.  A damped
  // chain of four free particles beside a pinned one (k = 50 N/m, c = 0.1
  // N s/m, 0.1 kg), its springs compressed to two thirds of their rest
  // length (so W drops their cross stiffness), under gravity; the error at
  // T = 0.5 s against CVODE BDF at rtol 1e-11, for dt = 2e-3 / 2^j,
  // j = 0 ... 4 (measured: 9.6e-3 m down to 6.2e-4 m).  The least-squares slope of
  // log(error) against log(dt) (order_fit.hpp) must be within 0.1 of 1,
  // every point in its asymptotic range.
  particles::Scene scene;
  scene.dimension = 2;
  scene.gravity = Eigen::Vector3d(0.0, -9.8, 0.0);
  for (int i = 0; i < 5; ++i) {
    particles::ParticleSpec p;
    p.position = Eigen::Vector3d(0.1 * i, -0.02 * i * i, 0.0);
    p.mass = 0.1;
    p.pinned = i == 0;
    scene.particles.push_back(p);
  }
  for (std::size_t i = 0; i + 1 < 5; ++i) {
    const double distance = (scene.particles[i + 1].position - scene.particles[i].position).norm();
    scene.springs.push_back({i, i + 1, 50.0, 1.5 * distance, 0.1});
  }
  const auto chain = particles::make_particle_system(scene);
  std::vector<double> y0(chain->dimension()), reference = y0;
  chain->initial_state(y0);
  SparseMatrixCsr J, W;
  chain->sparse_jacobian(0.0, y0, J);
  chain->definite_sparse_jacobian(0.0, y0, W);
  REQUIRE(W.value != J.value);  // the definite form is another matrix here
  reference = y0;
  SolveOptions tight;
  tight.rtol = 1e-11;
  tight.atol = 1e-13;
  REQUIRE(make_method("cvode:bdf")->integrate(*chain, 0.0, 0.5, reference, tight).status ==
          SolveStatus::ok);
  std::vector<double> dt, error;
  for (int j = 0; j <= 4; ++j) {
    std::vector<double> y = y0;
    SolveOptions options;
    options.dt = 2e-3 / std::pow(2.0, j);
    options.settings = {{"jacobian", "definite"}};
    REQUIRE(
        make_method("linearized-backward-euler")->integrate(*chain, 0.0, 0.5, y, options).status ==
        SolveStatus::ok);
    dt.push_back(*options.dt);
    error.push_back(position_gap(*chain, y, reference));
  }
  const std::vector<double> none(dt.size(), 0.0);
  const OrderFit fit = fit_order(dt, error, none, none, 1);
  INFO("slope " << fit.slope << ", " << fit.note);
  CHECK(fit.points_used == 5);
  CHECK(std::abs(fit.slope - 1.0) <= 0.1);
}

TEST_CASE(
    "the definite velocity system: Cholesky or CG with equal masses, LU or BiCGSTAB with "
    "unequal ones, all giving the dense LU's step",
    "[numeric][linear][definite]") {
  // A 2D chain of 40 free particles (160 states, above the dense limit of
  // 64) below a pinned one, its springs compressed and damped.  S = I - c
  // M^-1 Cv - c^2 M^-1 Kx is symmetric when the masses are equal (then
  // Cholesky, or CG for the iterative kind), not when they differ (then the
  // LU, or BiCGSTAB).  One step of dt = 1e-2 by either kind equals the dense
  // LU's on the same W to round-off: |S| ~ 1 + c^2 k / m ~ 1e2 here and the
  // Krylov solves stop at |S dv - r| <= 1e-12 |r|, so 1e-12 m is far above
  // the solves' error and far below any difference in W.  With a tolerance
  // no solve can reach (linear_rtol = 1e-300), CG gives up and Cholesky
  // takes the step.
  for (const bool equal_masses : {true, false}) {
    particles::Scene scene;
    scene.dimension = 2;
    scene.gravity = Eigen::Vector3d(0.0, -9.8, 0.0);
    for (int i = 0; i <= 40; ++i) {
      particles::ParticleSpec p;
      p.position = Eigen::Vector3d(0.05 * i, -0.001 * i * i, 0.0);
      p.mass = equal_masses ? 0.1 : 0.1 + 0.01 * (i % 3);
      p.pinned = i == 0;
      scene.particles.push_back(p);
    }
    for (std::size_t i = 0; i < 40; ++i) {
      const double distance =
          (scene.particles[i + 1].position - scene.particles[i].position).norm();
      scene.springs.push_back({i, i + 1, 100.0, 1.2 * distance, 0.2});
    }
    const auto chain = particles::make_particle_system(scene);
    std::vector<std::vector<double>> finals;
    for (const std::string linear_solver : {"dense", "sparse", "iterative", "unreachable"}) {
      std::vector<double> y(chain->dimension());
      chain->initial_state(y);
      SolveOptions options;
      options.dt = 1e-2;
      options.settings = {{"jacobian", "definite"}};
      if (linear_solver == "unreachable")
        options.settings.insert({{"linear_solver", "iterative"}, {"linear_rtol", "1e-300"}});
      else
        options.settings["linear_solver"] = linear_solver;
      const SolveResult r =
          make_method("linearized-backward-euler")->integrate(*chain, 0.0, 1e-2, y, options);
      REQUIRE(r.status == SolveStatus::ok);
      const std::string& used = r.statistics.jacobian_source;
      INFO(linear_solver << ": " << used);
      const std::string krylov = equal_masses ? "CG" : "BiCGSTAB";
      if (linear_solver == "sparse")
        CHECK(used == std::string("analytic, definite form (sparse ") +
                          (equal_masses ? "Cholesky" : "LU") + ", velocity system)");
      if (linear_solver == "iterative")
        CHECK(used.starts_with("analytic, definite form (" + krylov +
                               ", multigrid, velocity system: "));
      if (linear_solver == "iterative") CHECK(used.find("fallback") == std::string::npos);
      if (linear_solver == "unreachable")
        CHECK(used.ends_with(std::string("; sparse ") + (equal_masses ? "Cholesky" : "LU") +
                             " for 1 of 1 factorizations after 1 fallback)"));
      finals.push_back(y);
    }
    for (std::size_t k = 1; k < finals.size(); ++k) {
      INFO("solver " << k);
      CHECK(position_gap(*chain, finals[k], finals[0]) <= 1e-12);
    }
  }
}
