#pragma once
// `stepwise simulate`: one particle scene, one method, and what happened.
// Writes into the output folder, complete or not at all:
//   trajectory.csv  t, particle, x, y[, z], vx, vy[, vz]  (every particle in scene order,
//                   pinned ones included; a frame every output_every steps, and
//                   always the first and the last state; or every frame_dt
//                   seconds, the method landing there)
//   energy.csv      t, kinetic, gravity, spring, collision, total, px, py[, pz]
//   player.html     the scene player (player.hpp)
//   summary.json    status (ok, diverged or failed), t_end_reached, steps, rhs_evals,
//                   jacobian_evals, wall_seconds (the integration), write_seconds,
//                   method, step_control (fixed or adaptive), dt or tolerances,
//                   effects, warnings
// A run that diverges (a state entry non-finite or above divergence_factor
// times max(1, |y0|_max); see SolveOptions) stops there and keeps its frames up
// to the last finite state: that is a result, not an error.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "../integrators/integrator.hpp"
#include "../systems/particles/particle_system.hpp"

namespace stepwise {

// What the command line asks for; unset values come from the scene's
// [simulation] table, then from the defaults (method rk4; rtol 1e-6, atol 1e-9).
struct SimulateRequest {
  std::filesystem::path scene;
  std::optional<std::string> method;
  std::optional<double> dt, rtol, atol, until;
  std::optional<std::uint64_t> output_every;
  std::optional<double>
      frame_dt;  // frames at 0, frame_dt, 2 frame_dt, ... and until (not with output_every)
  std::map<std::string, std::string> settings;  // method settings (linear_solver = klu)
  // Threads of the scene's derivative (ParticleSystemOptions::threads; 0: the
  // machine's cores); the results are the same bits for any count
  unsigned threads = 0;
  std::filesystem::path out = "report/out/simulate";
  bool quiet = false;  // no progress on stderr (it shows only on a terminal anyway)
  // Told each warning as it arises (before the run for what is known then);
  // they are also in the outcome and in summary.json.
  std::function<void(const std::string&)> warn;
  // The scene's TOML text itself, instead of reading `scene` (which then only
  // names it in messages)
  std::optional<std::string> scene_text;
  // Told each frame, with the system (for its energies), after the files.
  std::function<void(const particles::ParticleSystem&, double t, std::span<const double> y)>
      observe;
  // false: no output folder, no files (a notebook's run): the outcome and
  // `observe` are all there is.
  bool write_files = true;
};

struct SimulateOutcome {
  SolveResult result;          // statistics.wall_seconds: the integration alone
  double write_seconds = 0.0;  // the observer's time: frames, energies, the player's record
  // A run that ends ok but may mislead: a scene that starts overlapping or
  // repeats springs (scene_warnings.hpp), a total energy that grew more than
  // 10 times the energy the scene has to exchange (there is no energy input),
  // a trajectory.csv above 100 MB.
  std::vector<std::string> warnings;
  std::string method;
  std::vector<std::string> effects;
  std::size_t frames = 0;
  std::filesystem::path folder;
  std::string player;  // where player.html went, or why it was not written
};

// Reads the scene and checks the whole request first: a bad scene or argument
// throws (UsageError, SceneError, MissingCapability: all std::invalid_argument) before
// anything is written.  Then simulates and commits the three files.
SimulateOutcome run_simulate(const SimulateRequest& request);

}  // namespace stepwise
