#pragma once
// Where implicit methods start to pay, measured (the hard-cases issue,
// section 4): on the stiff 32 x 32 cloth over 0.2 s, for k = 5e4 ... 5e7
// (shear 0.4 k), the wall time of
//   - each explicit method at its largest stable step of the ladder
//     dt = 1e-2 / 2^j, j = 0 ... 16 (stable: step_limit.hpp's instability(),
//     a run that neither diverges nor fails nor gains energy), and
//   - backward Euler and its linearized form at dt = 1e-2, the linearized
//     one with the exact Jacobian and with its definite form (setting
//     jacobian = definite), stable or not (the measure says which),
// each the median of `repeats` runs (backward Euler: one, it is slow).  The
// crossover is the smallest k at which linearized backward Euler is faster
// than every stable explicit run, itself stable or (require_stable false)
// not.  Also where one linearized step's time goes.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "systems/particles/scene.hpp"

namespace stepwise::benchmarks {

// The stiff cloth of experiments/scenes/stiff_cloth.toml, N x N, 10 g
// particles, stiffness k and shear 0.4 k, damping 0.5, pinned at two corners
particles::Scene stiff_cloth(std::size_t N, double k);

// x in the fewest digits that C++ streams give (5e+07)
std::string shortest(double x);

struct SweepRow {
  double k = 0.0;
  std::string method;
  double dt = 0.0;  // the step run (the ladder's largest stable one)
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;  // median of the repeats
  std::string instability;    // "" stable, else how it was not (at that dt)
};

struct SweepSettings {
  std::vector<double> stiffnesses{5e4, 5e5, 5e6, 5e7};
  std::vector<std::string> explicit_methods{"symplectic-euler", "verlet", "rk4"};
  // A name, or a name and one setting.  (Backward Euler with the definite
  // form is left out: its Newton iterations contract slowly, and in one run
  // with the LU it took 20 s against 1.8 s at k = 5e4, 99 s against 45 s
  // at 5e7.)
  std::vector<std::string> implicit_methods{"linearized-backward-euler",
                                            "linearized-backward-euler jacobian=definite",
                                            "backward-euler"};
  std::size_t cloth = 32;
  double until = 0.2, implicit_dt = 1e-2;
  int repeats = 3;
};

std::vector<SweepRow> run_stiffness_sweep(const SweepSettings& settings, std::ostream& progress);

// The smallest k at which the implicit run `method` (linearized backward
// Euler with the exact Jacobian unless named) beats the fastest stable
// explicit run; 0 if at none.
double crossover_stiffness(const std::vector<SweepRow>& rows, bool require_stable,
                           const std::string& method = "linearized-backward-euler");

// stiffness_sweep.csv (k,method,dt,steps,wall_seconds,stable,instability)
// and stiffness_sweep.json (its provenance) into a folder
void write_sweep(const std::vector<SweepRow>& rows, const SweepSettings& settings,
                 const std::string& folder);

// One linearized backward Euler step of dt on the N x N cloth of stiffness
// k, after five steps of motion, in its parts (ms, medians of 5): f, J (or
// its definite form), the velocity system's assembly and LU (Cholesky for
// the definite form; factor, without J), one solve, and a whole step (a
// tenth of ten).
struct StepProfile {
  double derivative = 0.0, jacobian = 0.0, factor = 0.0, solve = 0.0, whole = 0.0;
  std::string solver;  // "analytic (sparse LU, velocity system)" and the like
};
StepProfile profile_linearized_step(std::size_t N, double k, double dt, bool definite = false);

}  // namespace stepwise::benchmarks
