#pragma once
// Predict, then measure, the largest stable step of each method on a scene.
//
// Predict: the stiffest modes lambda_i of the scene's Jacobian at its initial
// state (stiffest_modes.hpp) are each a damped oscillator
//   x'' = -w^2 x - 2 z w x',   w = |lambda|,  z = -Re(lambda) / |lambda|,
// or, for a real lambda (the fast root of an overdamped pair), x'' = lambda x',
// whose one-step matrix under the method has spectral radius rho(h); the
// mode is stable while rho(h) <= 1.  A mode with Re(lambda) > 0 grows by
// itself (the physics, not the method) and sets no limit.  The predicted limit is the smallest,
// over the modes, of the largest h up to which rho stays <= 1 (bisected).
// This applies every method, split ones (symplectic Euler, Verlet) included,
// to the 2x2 modal system as it will run on the scene.  (Verlet carries its
// acceleration from step to step; with velocity-dependent forces that makes
// its step depend on the previous one, which one step from a fresh start
// does not see: its prediction is then approximate.)
//
// Measure: runs of the scene as `simulate` runs it, from its initial state
// over the horizon [0, until]: dt raised from a stable step (the prediction,
// or 0.1/|lambda|) in factors of 1.1 until a run is unstable, then bisected
// to a relative 1e-2 between the last stable and the first unstable step.
// Where stability is not monotonic in dt (contacts) this is the first limit
// a user raising dt meets.  A run is stable when it ends ok (neither
// diverged, by simulate's test, nor failed) and its total energy never
// rises above E(0) + 10 S(0), S(0) the energy the scene has to exchange
// (ParticleSystem::energy_scale: its energies' magnitudes plus the work
// gravity does over the scene's size; at least 1e-9 J): a scene without
// energy input gains none, and an unstable mode that saturates below the
// divergence test (a penalty contact ringing up, say) still shows as a gain.  The energy is
// sampled at 1000 points of each run.  The search stays within
// [until / 1e5, until / 10]: a limit beyond is reported as none, one below as 0.

#include <complex>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "../integrators/ode_system.hpp"
#include "../systems/particles/particle_system.hpp"
#include "output/output_files.hpp"

namespace stepwise {

struct StepLimitSettings {
  std::vector<std::string> methods;
  double until = 1.0;  // the horizon of the measuring runs, s
};

struct StepLimit {
  std::string method;
  double predicted_dt = 0.0;  // 0: unstable for |lambda| dt >= 1e-4; inf: none below 1e3/|lambda|
  double measured_dt = 0.0;   // 0: unstable down to until/1e5; inf: stable up to until/10
  std::string unstable_by;    // how the first unstable run failed: "diverged", "energy grew", ...
  std::complex<double> limiting_eigenvalue;  // the mode that sets the prediction
};

struct StepLimitResult {
  std::string scene;
  double until = 0.0;
  bool modes_converged = false;
  std::vector<std::complex<double>> modes;  // the stiffest eigenvalues found
  std::vector<StepLimit> limits;
};

// Spectral radius of one step of h of `method` on x'' = -w^2 x - 2 z w x'.
double modal_spectral_radius(const std::string& method, double omega, double zeta, double h);

// The predicted limit of a method for one mode lambda.
double predicted_step_limit(const std::string& method, std::complex<double> lambda);

// Whether a run of `method` (with its `settings`) at step dt over
// [0, until] from y0 is stable by the measure above; "" if it is, else how
// it was not.
std::string instability(const particles::ParticleSystem& system, std::span<const double> y0,
                        const std::string& method, double dt, double until,
                        const std::map<std::string, std::string>& settings = {});

// Predicts and measures on the scene's `system` from y0.
StepLimitResult run_step_limit(const particles::ParticleSystem& system, std::span<const double> y0,
                               const std::string& scene_name, const StepLimitSettings& settings);

// step_limit.csv and step_limit.json into the folder (not committed).
void write_step_limit(const StepLimitResult& result, const StepLimitSettings& settings,
                      OutputFolder& folder);

}  // namespace stepwise
