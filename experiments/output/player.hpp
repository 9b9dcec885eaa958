#pragma once
// The scene player: DIR/player.html, one self-contained page (canvas, no
// network) that plays a simulated trajectory.  The page is the template
// report/player.html with the run embedded as JSON in place of its
// placeholder: the frames (t and every particle's position, scene order,
// pinned ones included), the radii, the pinned flags, the spring pairs and the
// walls.  The page stays within a budget of about 10^6 coordinates (some
// 10 MB): frames beyond it are thinned evenly while recording, and a scene
// too large for two frames within it shows every s-th particle (and the
// springs between shown ones, at most 10^6).  The page says what it thinned.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "output_files.hpp"
#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene.hpp"

namespace stepwise {

// The observer that keeps the frames the page plays.
class PlayerFrames {
 public:
  // At most about `coordinate_budget` stored coordinates (frames x particles x D),
  // and never fewer than two frames: the first and the last.
  static constexpr std::size_t default_coordinate_budget = 1'000'000;
  explicit PlayerFrames(const particles::ParticleSystem& system,
                        std::size_t coordinate_budget = default_coordinate_budget);

  void record(double t, std::span<const double> y);

  std::size_t max_frames() const { return max_frames_; }
  // Particle i is shown when i % particle_stride() == 0
  std::size_t particle_stride() const { return particle_stride_; }
  std::size_t shown_particles() const { return shown_particles_; }
  std::size_t recorded() const { return recorded_; }  // frames offered to record()
  std::size_t shown() const;                          // frames the page will play
  // Every shown frame's time, in order; the last recorded frame is always the last
  std::vector<double> times() const;
  // Positions of shown frame f: D x shown_particles, column-major
  std::span<const double> positions(std::size_t f) const;

 private:
  void thin();  // keep every other stored frame, double the stride
  bool last_apart(std::size_t f) const { return !last_stored_ && f + 1 == shown(); }
  const particles::ParticleSystem& system_;
  std::size_t D_, N_;
  std::size_t particle_stride_, shown_particles_;
  std::size_t max_frames_;
  std::size_t stride_ = 1;  // store every stride_-th recorded frame
  std::size_t recorded_ = 0;
  std::vector<double> t_;                   // stored frames
  std::vector<double> p_;                   // D N per stored frame
  double last_t_ = 0.0;                     // the most recent recorded frame, kept apart
  std::vector<double> last_p_, v_, all_p_;  // last_p_: shown particles; all_p_: every one
  bool last_stored_ = false;                // is the most recent frame also in t_, p_?
};

// Where the page template is looked for: player.html in report_directory()
// (data_paths.hpp).
std::filesystem::path player_template();

// How the run ended, as summary.json says: a run that diverged or failed
// says so on the page, with the time.
struct PlayerEnding {
  std::string status = "ok";  // ok, diverged, failed
  std::string message;
  double t_end_reached = 0.0;
};

// The page's data, as the JSON object the template's script reads.
std::string player_json(const particles::Scene& scene, const PlayerFrames& frames,
                        const std::string& title, const PlayerEnding& ending = {});

// Opens player.html in `folder` (committed with the folder's other files) and
// returns a line for the user.  A template that cannot be read is not an
// error of the run: nothing is opened and the line says why.
std::string write_player(OutputFolder& folder, const particles::Scene& scene,
                         const PlayerFrames& frames, const std::string& title,
                         const PlayerEnding& ending = {},
                         const std::filesystem::path& template_path = player_template());

}  // namespace stepwise
