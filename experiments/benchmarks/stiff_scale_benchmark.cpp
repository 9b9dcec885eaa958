// What the linear algebra of stiff solvers costs as scenes grow (the
// hard-cases issue, section 5):
//   - cvode:bdf on the 32 x 32 stiff cloth with the dense, KLU and GMRES
//     linear solvers (the same tolerances, the same 2 ms of motion);
//   - our backward Euler and linearized backward Euler on N x N stiff
//     cloths, N = 16, 32, 64 (and 128 for some), ten steps at dt = 1e-2, on
//     the velocity system by BiCGSTAB with the multigrid (the default
//     above 1000 states) or Jacobi preconditioner, and by the sparse LU
//     (the default below): the multigrid keeps the iterations per solve
//     nearly flat, so its cost grows about linearly with N^2, where
//     Jacobi's iterations and the LU's fill grow.
//   - linearized backward Euler with the definite Jacobian (jacobian =
//     definite) on the same cloths, by Cholesky and by CG with the multigrid;
//   - first, the stiffness sweep (stiffness_sweep.hpp: explicit methods at
//     their stable steps against the linearized form with either Jacobian)
//     and the profile of one linearized step with either Jacobian;
//   - the multigrid cases again on 2 threads (N = 32, 64, 128), the
//     velocity system's products on the system's threads;
//   - rk4 on N x N stiff cloths, N = 32, 64, 128, on one thread and two
//     (ParticleSystemOptions::threads): the derivative's loops and rk4's
//     stage sums split by particles (OdeSystem::for_each_part);
//   - last, the ratios of the per-step cases that ran: backward Euler
//     against the linearized form on the same solver, and each linearized
//     form's growth per 4x particles.
// Run:  build/release/experiments/benchmarks/stiff_scale_benchmark
// (the dense CVODE case factors a 6144 x 6144 matrix a few times: about a minute).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>

#include "experiments/output/output_files.hpp"
#include "integrators/registry.hpp"
#include "stiffness_sweep.hpp"
#include "systems/particles/generators.hpp"
#include "systems/particles/particle_system.hpp"

using namespace stepwise;
using namespace stepwise::particles;

namespace {

// Seconds per step of each implicit case ("backward_euler_multigrid/32"), the
// mean over its iterations, for the summary printed after the benchmarks
std::map<std::string, double>& seconds_per_step() {
  static std::map<std::string, double> recorded;
  return recorded;
}

void solve(benchmark::State& state, const std::string& method, const SolveOptions& options,
           std::size_t N, double T, unsigned threads = 1, const std::string& record = "") {
  const auto system = make_particle_system(benchmarks::stiff_cloth(N, 5e4), {.threads = threads});
  std::vector<double> y0(system->dimension()), y(system->dimension());
  system->initial_state(y0);
  auto integrator = make_method(method);
  SolveStatistics last;
  std::chrono::steady_clock::duration spent{};
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    y = y0;
    const SolveResult result = integrator->integrate(*system, 0.0, T, y, options);
    if (result.status != SolveStatus::ok) state.SkipWithError(result.message.c_str());
    last = result.statistics;
    benchmark::DoNotOptimize(y.data());
    spent += std::chrono::steady_clock::now() - start;
  }
  if (!record.empty() && last.steps > 0 && state.iterations() > 0)
    seconds_per_step()[record] = std::chrono::duration<double>(spent).count() /
                                 static_cast<double>(state.iterations() * last.steps);
  state.counters["states"] = static_cast<double>(system->dimension());
  state.counters["threads"] = static_cast<double>(system->threads());
  state.counters["steps"] = static_cast<double>(last.steps);
  state.counters["rhs_evals"] = static_cast<double>(last.rhs_evals);
  // Seconds per step
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(last.steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["setups"] = static_cast<double>(last.linear_solver_setups);
  state.counters["solves"] = static_cast<double>(last.linear_solves);
  // "analytic (BiCGSTAB, multigrid, velocity system: 279 iterations)"
  const std::string& used = last.jacobian_source;
  if (const auto colon = used.find(": "); colon != std::string::npos && last.linear_solves > 0)
    state.counters["krylov_per_solve"] =
        std::stod(used.substr(colon + 2)) / static_cast<double>(last.linear_solves);
}

void BM_cvode_bdf_stiff_cloth_32(benchmark::State& state, const char* linear_solver) {
  SolveOptions options;
  options.rtol = 1e-6;
  options.atol = 1e-9;
  options.settings["linear_solver"] = linear_solver;
  solve(state, "cvode:bdf", options, 32, 2e-3);
}
BENCHMARK_CAPTURE(BM_cvode_bdf_stiff_cloth_32, dense, "dense")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_cvode_bdf_stiff_cloth_32, klu, "klu")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_cvode_bdf_stiff_cloth_32, gmres, "gmres")->Unit(benchmark::kMillisecond);

// Ten steps of dt = 1e-2 on an N x N stiff cloth with one linear solver
void BM_implicit_stiff_cloth(benchmark::State& state, const char* name, const char* method,
                             const char* linear_solver, const char* preconditioner,
                             const char* jacobian = "exact", unsigned threads = 1) {
  SolveOptions options;
  options.dt = 1e-2;
  options.settings["linear_solver"] = linear_solver;
  options.settings["jacobian"] = jacobian;
  if (*preconditioner) options.settings["preconditioner"] = preconditioner;
  solve(state, method, options, static_cast<std::size_t>(state.range(0)), 0.1, threads,
        std::string(name) + "/" + std::to_string(state.range(0)));
}
#define STIFF_CLOTH_CASE(name, method, linear_solver, ...)                                    \
  BENCHMARK_CAPTURE(BM_implicit_stiff_cloth, name, #name, method, linear_solver, __VA_ARGS__) \
      ->Arg(16)                                                                        \
      ->Arg(32)                                                                        \
      ->Arg(64)                                                                        \
      ->Unit(benchmark::kMillisecond)
STIFF_CLOTH_CASE(backward_euler_multigrid, "backward-euler", "iterative", "multigrid")->Arg(128);
STIFF_CLOTH_CASE(backward_euler_jacobi, "backward-euler", "iterative", "jacobi");
STIFF_CLOTH_CASE(backward_euler_sparse_lu, "backward-euler", "sparse", "")->Arg(128);
STIFF_CLOTH_CASE(linearized_multigrid, "linearized-backward-euler", "iterative", "multigrid")
    ->Arg(128);
STIFF_CLOTH_CASE(linearized_jacobi, "linearized-backward-euler", "iterative", "jacobi");
STIFF_CLOTH_CASE(linearized_sparse_lu, "linearized-backward-euler", "sparse", "")->Arg(128);
// The definite form (jacobian = definite): Cholesky of the symmetric positive
// definite velocity system, or CG with the multigrid on it (its
// krylov_per_solve counts CG iterations, each half a BiCGSTAB one)
STIFF_CLOTH_CASE(linearized_definite_cholesky, "linearized-backward-euler", "sparse", "",
                 "definite")
    ->Arg(128);
STIFF_CLOTH_CASE(linearized_definite_multigrid, "linearized-backward-euler", "iterative",
                 "multigrid", "definite")
    ->Arg(128);
// The multigrid cases on 2 threads: the derivative's loops and the Krylov
// solvers' and the V-cycle's products by rows (sparse_rows.hpp) on the
// system's team; the 32 x 32 cloth (1022 free particles) is below
// ParticleSystemOptions::parallel_minimum and runs on one thread
#define STIFF_CLOTH_2_THREADS_CASE(name, method, jacobian)                                 \
  BENCHMARK_CAPTURE(BM_implicit_stiff_cloth, name##_2_threads, #name "_2_threads", method, \
                    "iterative", "multigrid", jacobian, 2u)                                \
      ->Arg(32)                                                                            \
      ->Arg(64)                                                                            \
      ->Arg(128)                                                                           \
      ->UseRealTime()                                                                      \
      ->Unit(benchmark::kMillisecond)
STIFF_CLOTH_2_THREADS_CASE(backward_euler_multigrid, "backward-euler", "exact");
STIFF_CLOTH_2_THREADS_CASE(linearized_multigrid, "linearized-backward-euler", "exact");
STIFF_CLOTH_2_THREADS_CASE(linearized_definite_multigrid, "linearized-backward-euler", "definite");

// The 32 x 32 scene as shipped: 2 s of linearized backward Euler at dt = 1e-2.
// Once the cloth swings, compressed springs make the velocity system
// indefinite and BiCGSTAB hands many factorizations to the LU.
void BM_stiff_cloth_two_seconds(benchmark::State& state, const char* linear_solver) {
  SolveOptions options;
  options.dt = 1e-2;
  options.settings["linear_solver"] = linear_solver;
  solve(state, "linearized-backward-euler", options, 32, 2.0);
}
BENCHMARK_CAPTURE(BM_stiff_cloth_two_seconds, sparse_lu, "sparse")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_stiff_cloth_two_seconds, multigrid, "iterative")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// Both cores: rk4 at its stable step (2e-4, the cloth's omega h ~ 1) over
// 20 ms of an N x N stiff cloth on 1 and 2 threads (the same bits).  The
// ratio of the two lines is the speed-up; compare lines of one run only.
void BM_rk4_stiff_cloth_threads(benchmark::State& state) {
  SolveOptions options;
  options.dt = 2e-4;
  solve(state, "rk4", options, static_cast<std::size_t>(state.range(0)), 0.02,
        static_cast<unsigned>(state.range(1)));
}
BENCHMARK(BM_rk4_stiff_cloth_threads)
    ->Args({32, 1})
    ->Args({32, 2})
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({128, 1})
    ->Args({128, 2})
    ->UseRealTime()  // the counters' rates by wall time: the workers' time is not the caller's
    ->Unit(benchmark::kMillisecond);

// The stiffness sweep and the step profile (stiffness_sweep.hpp), printed,
// and its table as CSV when asked
void run_sweep(const std::string& folder) {
  std::cout << "Stiffness sweep: the 32 x 32 stiff cloth over 0.2 s (explicit methods at the "
               "largest stable step of dt = 1e-2 / 2^j; implicit ones at 1e-2)\n";
  const benchmarks::SweepSettings settings;
  const std::vector<benchmarks::SweepRow> rows =
      benchmarks::run_stiffness_sweep(settings, std::cout);
  const auto print_crossover = [&](const std::string& method, bool stable) {
    const double k = benchmarks::crossover_stiffness(rows, stable, method);
    std::cout << "crossover" << (stable ? "" : " (its run may gain energy)") << ": " << method
              << " at dt 1e-2" << (stable ? ", stable," : "") << " beats every stable explicit run "
              << (k > 0.0 ? "from k = " + benchmarks::shortest(k) + " N/m" : "at no k of the sweep")
              << "\n";
  };
  print_crossover("linearized-backward-euler", true);
  print_crossover("linearized-backward-euler", false);
  print_crossover("linearized-backward-euler jacobian=definite", true);
  if (!folder.empty()) {
    benchmarks::write_sweep(rows, settings, folder);
    std::cout << "wrote " << folder << "/stiffness_sweep.csv (stepwise plot " << folder << ")\n";
  }
  for (const bool definite : {false, true})
    for (const std::size_t N : {32, 64}) {
      const benchmarks::StepProfile p = benchmarks::profile_linearized_step(N, 5e6, 5e-3, definite);
      const double parts = p.derivative + p.jacobian + p.factor + p.solve;
      std::cout << "one linearized backward Euler step" << (definite ? " (jacobian=definite)" : "")
                << ", " << N << " x " << N << " cloth, k 5e6, dt 5e-3: " << p.whole << " ms; f "
                << p.derivative << " ms, J " << p.jacobian
                << " ms, assembly + factorization or preconditioner setup " << p.factor
                << " ms, solve " << p.solve << " ms (" << p.solver
                << "), the rest (not broken down: the first step's ordering of the unknowns "
                   "shared over ten, the method's setup, the step's vectors) ";
      // The parts are timed apart on a warm solver: under noise they can add
      // up to more than the whole, and a negative rest would mislead
      if (p.whole >= parts)
        std::cout << p.whole - parts << " ms\n";
      else
        std::cout << "below the timing noise: the parts, timed apart, add up to " << parts - p.whole
                  << " ms more than the whole\n";
    }
}

// The targets' ratios from the per-step cases that ran: backward Euler
// against the linearized form on the same solver, and each linearized
// form's growth per 4x particles (N to 2N)
void print_per_step_summary() {
  const std::map<std::string, double>& at = seconds_per_step();
  const auto precision = std::cout.precision(2);
  const auto ratio = [&](const std::string& over, const std::string& under) {
    const auto a = at.find(over), b = at.find(under);
    return a != at.end() && b != at.end() && b->second > 0.0 ? a->second / b->second : 0.0;
  };
  const std::vector<int> sizes = {16, 32, 64, 128};
  bool header = false;
  for (const char* solver : {"multigrid", "sparse_lu", "multigrid_2_threads"})
    for (const int N : sizes)
      if (const double r = ratio(std::string("backward_euler_") + solver + "/" + std::to_string(N),
                                 std::string("linearized_") + solver + "/" + std::to_string(N));
          r > 0.0) {
        if (!header) std::cout << "backward Euler per step against the linearized form:\n";
        header = true;
        std::cout << "  " << solver << ", " << N << " x " << N << ": " << r << "x\n";
      }
  header = false;
  for (const char* form :
       {"linearized_multigrid", "linearized_sparse_lu", "linearized_definite_cholesky",
        "linearized_definite_multigrid", "linearized_multigrid_2_threads",
        "linearized_definite_multigrid_2_threads"})
    for (std::size_t i = 0; i + 1 < sizes.size(); ++i)
      if (const double r = ratio(std::string(form) + "/" + std::to_string(sizes[i + 1]),
                                 std::string(form) + "/" + std::to_string(sizes[i]));
          r > 0.0) {
        if (!header) std::cout << "per-step growth per 4x particles:\n";
        header = true;
        std::cout << "  " << form << ", " << sizes[i] << " to " << sizes[i + 1] << ": " << r
                  << "x\n";
      }
  std::cout.precision(precision);
}

}  // namespace

// Google Benchmark's flags, and ours: --sweep_only (no Google benchmarks),
// --no_sweep, --sweep_out=DIR (the sweep's table, for `stepwise plot DIR`)
int main(int argc, char** argv) {
  set_command_line(argc, argv);
  bool sweep = true, only_sweep = false;
  std::string sweep_out;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no_sweep") == 0)
      sweep = false;
    else if (std::strcmp(argv[i], "--sweep_only") == 0)
      only_sweep = true;
    else if (std::strncmp(argv[i], "--sweep_out=", 12) == 0)
      sweep_out = argv[i] + 12;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    if (sweep || only_sweep) run_sweep(sweep_out);
  } catch (const std::exception& e) {
    std::cerr << "stiff_scale_benchmark: " << e.what() << "\n";
    return 1;
  }
  if (!only_sweep) {
    benchmark::RunSpecifiedBenchmarks();
    print_per_step_summary();
  }
  benchmark::Shutdown();
  return 0;
}
