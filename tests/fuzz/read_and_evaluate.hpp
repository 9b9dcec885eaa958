#pragma once
// What the scene-reader fuzzer does with one input, shared with the test that
// replays its regression corpus (tests/fuzz/regressions/): the text is either
// a scene or a located SceneError, never another exception.  A scene that
// reads is also built into its particle system, and its derivative, energy and
// sparse Jacobian are evaluated once at y0, so degenerate geometry (coincident
// particles, zero rest lengths) is exercised too.

#include <cstddef>
#include <string_view>
#include <vector>

#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene_reader.hpp"

namespace stepwise::fuzzing {

// Evaluating the system is linear in its size; larger scenes are read only,
// so each input stays fast.
inline constexpr std::size_t max_evaluated_particles = 20'000;

// True if the text is a scene (then built and evaluated), false if it is
// refused with a SceneError; anything else escapes.
inline bool read_and_evaluate(std::string_view text) {
  using namespace particles;
  Scene scene;
  try {
    scene = read_scene_text(text, "fuzz.toml");
  } catch (const SceneError&) {
    return false;
  }
  if (scene.particles.size() > max_evaluated_particles) return true;
  // The reader has checked the scene, so building it must not throw.  One
  // thread: the threaded sums are tested for their bits elsewhere
  // (threads_test.cpp), and their coverage would draw the fuzzer to large
  // scenes, each evaluated slowly.
  const std::unique_ptr<ParticleSystem> system = make_particle_system(scene, {.threads = 1});
  std::vector<double> y(system->dimension()), dydt(system->dimension());
  system->initial_state(y);
  system->derivative(0.0, y, dydt);
  system->energy(y);
  SparseMatrixCsr J;
  system->sparse_jacobian(0.0, y, J);
  return true;
}

}  // namespace stepwise::fuzzing
