#pragma once
// The lab (lab.html): stepwise's own methods on one particle scene, side by
// side at one step size, advanced a few steps per animation frame.  Compiled
// to WebAssembly for the page (lab_bindings.cpp) and natively for its tests.
// It uses integrators/ and systems/ as `stepwise simulate` does: the scene
// reader, make_particle_system, the methods' own integrate(), the same
// SolveOptions (dt; the divergence bound; largest_magnitude).  Each piece of
// a method's run continues the earlier pieces (SolveOptions::continues), so
// after N steps, taken in any number of pieces, the state is the one
// `stepwise simulate --until N*dt` ends with, bit for bit.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "integrators/integrator.hpp"
#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene.hpp"

namespace stepwise::lab {

inline constexpr std::size_t max_lanes = 4;

// The methods the lab offers, in listing order: our own fixed-step methods.
// (dopri5 takes tolerances or runs its own fixed-step driver; the lab runs
// every method at one dt, continuing each run frame by frame.)
std::vector<const MethodInfo*> lab_methods();
const MethodInfo& lab_method(std::string_view name);  // throws UsageError naming the known ones

// One method's run on the scene.
struct Lane {
  std::string method;
  std::unique_ptr<Integrator> integrator;
  std::vector<double> y;
  double t = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t rhs_evals = 0;
  SolveStatus status = SolveStatus::ok;
  // Why it ended ("state diverged at t = ... (step ...)") and when.  A run
  // that diverged keeps the last state it showed, at t: the one before the
  // piece in which it blew up.
  std::string message;
  double t_ended = 0.0;
  particles::Energy energy;  // at t, as energy.csv has it
};

class LabSession {
 public:
  // Reads the scene; throws particles::SceneError (located in `file_name`)
  // for a scene that cannot be read and UsageError for one whose energies
  // would overflow.
  LabSession(std::string_view scene_text, const std::string& file_name);

  const particles::Scene& scene() const { return scene_; }
  const particles::ParticleSystem& system() const { return *system_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The scene's [simulation] dt, else 1e-3 s
  double scene_dt() const;

  // Every method from the scene's initial state, at step dt.  Throws
  // UsageError for an unknown method, a dt not finite and > 0, or no method
  // or more than max_lanes, and MissingCapability for a method the scene
  // cannot take (Verlet where every particle is pinned).
  void start(const std::vector<std::string>& methods, double dt);
  // Every method still running takes `steps` more steps; one that diverged
  // or failed stays where it ended, with its message.
  void advance(std::uint64_t steps);

  double dt() const { return dt_; }
  std::size_t lane_count() const { return lanes_.size(); }
  const Lane& lane(std::size_t i) const { return lanes_.at(i); }
  // Positions and velocities of every particle of lane i, pinned included,
  // in scene order, D x particle_count() each, column-major
  void scene_state(std::size_t i, std::span<double> p_all, std::span<double> v_all) const;

 private:
  particles::Scene scene_;
  std::unique_ptr<particles::ParticleSystem> system_;
  std::vector<std::string> warnings_;
  std::vector<double> y0_;
  double y0_magnitude_ = 0.0;
  double dt_ = 0.0;
  std::vector<Lane> lanes_;
  std::vector<double> piece_start_;
  SolveOptions options_for(double dt) const;
};

}  // namespace stepwise::lab
