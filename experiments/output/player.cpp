#include "player.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "experiments/data_paths.hpp"

namespace stepwise {

namespace {

// Every s-th particle, s the smallest that fits two frames into the budget
std::size_t stride_for(std::size_t D, std::size_t N, std::size_t budget) {
  const std::size_t two_frames = 2 * D * std::max<std::size_t>(1, N);
  return two_frames <= budget ? 1 : (two_frames + budget - 1) / budget;
}

}  // namespace

PlayerFrames::PlayerFrames(const particles::ParticleSystem& system, std::size_t coordinate_budget)
    : system_(system),
      D_(std::size_t(system.space_dimension())),
      N_(system.particle_count()),
      particle_stride_(stride_for(D_, N_, coordinate_budget)),
      shown_particles_((N_ + particle_stride_ - 1) / particle_stride_),
      max_frames_(std::max<std::size_t>(
          2, coordinate_budget / (D_ * std::max<std::size_t>(1, shown_particles_)))),
      last_p_(D_ * shown_particles_),
      v_(D_ * N_),
      all_p_(D_ * N_) {}

void PlayerFrames::thin() {
  // Keep stored frames 0, 2, 4, ...: every (2 stride)-th recorded frame
  const std::size_t frame = D_ * shown_particles_;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < t_.size(); f += 2, ++kept) {
    t_[kept] = t_[f];
    std::copy_n(p_.begin() + std::ptrdiff_t(f * frame), frame,
                p_.begin() + std::ptrdiff_t(kept * frame));
  }
  t_.resize(kept);
  p_.resize(kept * frame);
  stride_ *= 2;
}

void PlayerFrames::record(double t, std::span<const double> y) {
  system_.scene_state(y, all_p_, v_);
  for (std::size_t i = 0, shown = 0; i < N_; i += particle_stride_, ++shown)
    std::copy_n(all_p_.begin() + std::ptrdiff_t(D_ * i), D_,
                last_p_.begin() + std::ptrdiff_t(D_ * shown));
  last_t_ = t;
  if (recorded_ % stride_ == 0 && t_.size() >= max_frames_) thin();
  last_stored_ = recorded_ % stride_ == 0;
  if (last_stored_) {
    t_.push_back(t);
    p_.insert(p_.end(), last_p_.begin(), last_p_.end());
  }
  ++recorded_;
}

// The last recorded frame ends the shown ones: after the stored frames, or in
// place of the last stored one when they fill the budget
std::size_t PlayerFrames::shown() const {
  if (recorded_ == 0 || last_stored_) return t_.size();
  return std::min(t_.size() + 1, max_frames_);
}

std::vector<double> PlayerFrames::times() const {
  std::vector<double> t(shown());
  for (std::size_t f = 0; f < t.size(); ++f) t[f] = last_apart(f) ? last_t_ : t_[f];
  return t;
}

std::span<const double> PlayerFrames::positions(std::size_t f) const {
  if (last_apart(f)) return last_p_;
  const std::size_t frame = D_ * shown_particles_;
  return std::span<const double>(p_).subspan(f * frame, frame);
}

std::filesystem::path player_template() { return report_directory() / "player.html"; }

namespace {

// Shortest round-trip text of x
void append_exact(std::string& out, double x) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

// A coordinate to `decimals` places (trailing zeros dropped), or to six
// significant digits when that is shorter; null when not finite.
void append_coordinate(std::string& out, double x, int decimals) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char fixed[64], general[32];
  const std::to_chars_result f =
      std::to_chars(fixed, fixed + sizeof fixed, x, std::chars_format::fixed, decimals);
  char* general_end =
      std::to_chars(general, general + sizeof general, x, std::chars_format::general, 6).ptr;
  if (f.ec == std::errc{}) {
    char* end = f.ptr;
    if (std::find(fixed, end, '.') != end) {
      while (end[-1] == '0') --end;
      if (end[-1] == '.') --end;
    }
    if (end - fixed == 2 && fixed[0] == '-' && fixed[1] == '0') {
      out += '0';
      return;
    }
    if (end - fixed <= general_end - general) {
      out.append(fixed, end);
      return;
    }
  }
  out.append(general, general_end);
}

template <class Range, class Append>
void append_array(std::string& out, const Range& values, Append append) {
  out += '[';
  bool first = true;
  for (const auto& value : values) {
    if (!first) out += ',';
    append(out, value);
    first = false;
  }
  out += ']';
}

// Places after the point that resolve 1e-4 of the first frame's size
int decimals_for(const PlayerFrames& frames, std::size_t D) {
  if (frames.shown() == 0) return 4;
  const std::span<const double> p0 = frames.positions(0);
  double extent = 0.0;
  for (std::size_t k = 0; k < D; ++k) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t i = k; i < p0.size(); i += D) {
      lo = std::min(lo, p0[i]);
      hi = std::max(hi, p0[i]);
    }
    if (hi > lo && std::isfinite(hi - lo)) extent = std::max(extent, hi - lo);
  }
  if (extent == 0.0) extent = 1.0;
  return std::clamp(int(std::ceil(-std::log10(extent * 1e-4))), 0, 12);
}

// JSON that may stand inside a <script> element: no '<' at all, so neither
// "</script>" nor "<!--" can end or change it.  A '<' can only be inside a
// JSON string, where \u003c is the same character.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

constexpr const char* placeholder = "/*STEPWISE_PLAYER_DATA*/null";
constexpr std::size_t max_page_springs = 1'000'000;

}  // namespace

std::string player_json(const particles::Scene& scene, const PlayerFrames& frames,
                        const std::string& title, const PlayerEnding& ending) {
  const std::size_t D = std::size_t(scene.dimension);
  const int decimals = decimals_for(frames, D);
  const auto exact = [](std::string& out, double x) { append_exact(out, x); };
  std::string json;
  json.reserve(frames.shown() * scene.particles.size() * D * 8 + 4096);
  json += "{\"title\":" + json_string(title);
  json += ",\"status\":" + json_string(ending.status);
  json += ",\"message\":" + json_string(ending.message);
  json += ",\"t_end_reached\":";
  exact(json, ending.t_end_reached);
  json += ",\"dimension\":" + std::to_string(D);
  json += ",\"recorded_frames\":" + std::to_string(frames.recorded());
  json += ",\"t\":";
  append_array(json, frames.times(), exact);
  json += ",\"frames\":[";
  for (std::size_t f = 0; f < frames.shown(); ++f) {
    if (f) json += ",\n";
    append_array(json, frames.positions(f),
                 [decimals](std::string& out, double x) { append_coordinate(out, x, decimals); });
  }
  // The shown particles (every stride-th), and the springs between them, renumbered
  const std::size_t stride = frames.particle_stride();
  std::vector<const particles::ParticleSpec*> shown;
  for (std::size_t i = 0; i < scene.particles.size(); i += stride)
    shown.push_back(&scene.particles[i]);
  std::vector<const particles::SpringSpec*> springs;
  for (const particles::SpringSpec& s : scene.springs)
    if (s.a % stride == 0 && s.b % stride == 0 && springs.size() < max_page_springs)
      springs.push_back(&s);
  json += "],\n\"radius\":";
  append_array(json, shown, [&](std::string& out, const particles::ParticleSpec* p) {
    append_exact(out, p->radius);
  });
  json += ",\"pinned\":";
  append_array(json, shown, [](std::string& out, const particles::ParticleSpec* p) {
    out += p->pinned ? '1' : '0';
  });
  json += ",\"springs\":";
  append_array(json, springs, [stride](std::string& out, const particles::SpringSpec* s) {
    out += std::to_string(s->a / stride) + ',' + std::to_string(s->b / stride);
  });
  json += ",\"scene_particles\":" + std::to_string(scene.particles.size());
  json += ",\"particle_stride\":" + std::to_string(stride);
  json += ",\"scene_springs\":" + std::to_string(scene.springs.size());
  json += ",\"walls\":";
  append_array(json, scene.walls, [&](std::string& out, const particles::WallSpec& w) {
    std::vector<double> v;
    for (std::size_t k = 0; k < D; ++k) v.push_back(w.point[Eigen::Index(k)]);
    for (std::size_t k = 0; k < D; ++k) v.push_back(w.normal[Eigen::Index(k)]);
    append_array(out, v, exact);
  });
  json += "}";
  return script_safe(json);
}

std::string write_player(OutputFolder& folder, const particles::Scene& scene,
                         const PlayerFrames& frames, const std::string& title,
                         const PlayerEnding& ending, const std::filesystem::path& template_path) {
  std::ifstream in(template_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || text.str().empty())
    return "player: not written, its template " + template_path.string() + " cannot be read";
  std::string page = text.str();
  const std::size_t at = page.find(placeholder);
  if (at == std::string::npos)
    return "player: not written, its template " + template_path.string() + " has no " + placeholder;
  page.replace(at, std::char_traits<char>::length(placeholder),
               player_json(scene, frames, title, ending));
  folder.open("player.html") << page;
  std::string line = "player: " + folder.final_path("player.html").string() + " (" +
                     std::to_string(frames.shown()) + (frames.shown() == 1 ? " frame" : " frames");
  if (frames.shown() < frames.recorded())
    line += " of the " + std::to_string(frames.recorded()) + " in trajectory.csv";
  if (frames.particle_stride() > 1)
    line += "; every " + std::to_string(frames.particle_stride()) + "th particle, " +
            std::to_string(frames.shown_particles()) + " of " +
            std::to_string(scene.particles.size());
  return line + ")";
}

}  // namespace stepwise
