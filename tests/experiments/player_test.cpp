#include "experiments/output/player.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

using namespace stepwise;
namespace fs = std::filesystem;

namespace {

// Three particles in 2D: 0 pinned at the origin, 1 and 2 free, a spring 0-1 and 1-2
particles::Scene three_particles() {
  particles::Scene scene;
  scene.dimension = 2;
  scene.particles.resize(3);
  scene.particles[0].pinned = true;
  scene.particles[1].position = {0.5, 0.0, 0.0};
  scene.particles[2].position = {1.0, 0.0, 0.0};
  scene.particles[2].radius = 0.25;
  scene.springs = {{0, 1, 10.0, 0.5, 0.0}, {1, 2, 10.0, 0.5, 0.0}};
  return scene;
}

// A state y = [p1; p2; v1; v2] at time t: particle 1 at (t, 2t), particle 2 at (1, 0)
std::vector<double> state_at(double t) { return {t, 2 * t, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0}; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The scene and a player that recorded its first frame
struct OneFrame {
  particles::Scene scene = three_particles();
  std::unique_ptr<particles::ParticleSystem> system = particles::make_particle_system(scene);
  PlayerFrames frames{*system};
  OneFrame() { frames.record(0.0, state_at(0.0)); }
};

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("stepwise-test-player-" + name);
  fs::remove_all(folder);
  return folder;
}

}  // namespace

TEST_CASE(
    "the player keeps every frame up to its budget, beyond it an even subset with the first and "
    "the last",
    "[unit][player]") {
  const particles::Scene scene = three_particles();
  const auto system = particles::make_particle_system(scene);
  const std::size_t max_frames = GENERATE(2, 3, 10);
  const std::size_t recorded = GENERATE(1, 2, 9, 10, 11, 57, 1000);
  PlayerFrames frames(*system, max_frames * 3 * 2);
  REQUIRE(frames.max_frames() == max_frames);
  const double h = 0.01;
  for (std::size_t n = 0; n < recorded; ++n) frames.record(double(n) * h, state_at(double(n) * h));
  CAPTURE(max_frames, recorded);

  CHECK(frames.recorded() == recorded);
  const std::vector<double> t = frames.times();
  REQUIRE(t.size() == frames.shown());
  if (recorded <= max_frames) CHECK(frames.shown() == recorded);
  // Never more than the budget, and thinning halves at most once below it
  CHECK(frames.shown() <= max_frames);
  CHECK(frames.shown() >= std::min(recorded, max_frames / 2));
  CHECK(t.front() == 0.0);
  CHECK(t.back() == double(recorded - 1) * h);
  // Every frame but the last is every s-th recorded frame, for one stride s
  if (t.size() >= 3) {
    const double stride = t[1] - t[0];
    for (std::size_t f = 1; f + 1 < t.size(); ++f)
      CHECK_THAT(t[f] - t[f - 1], Catch::Matchers::WithinRel(stride, 1e-9));
  }
  // Each frame holds the positions of its own time, the pinned particle included
  for (std::size_t f = 0; f < t.size(); ++f) {
    const std::span<const double> p = frames.positions(f);
    REQUIRE(p.size() == 6);
    CHECK(p[0] == 0.0);
    CHECK(p[1] == 0.0);
    CHECK(p[2] == t[f]);
    CHECK(p[3] == 2 * t[f]);
    CHECK(p[4] == 1.0);
    CHECK(p[5] == 0.0);
  }
}

TEST_CASE(
    "the player's data holds the frames to 1e-4 of the scene's size, the radii, pins and springs",
    "[unit][player]") {
  const particles::Scene scene = three_particles();
  const auto system = particles::make_particle_system(scene);
  PlayerFrames frames(*system);
  frames.record(0.0, state_at(0.0));
  frames.record(0.123456, state_at(0.123456));
  const std::string json = player_json(scene, frames, "three </script> particles");
  // The first frame spans 1 m: four decimals, trailing zeros dropped
  CHECK(json.find("\"frames\":[[0,0,0,0,1,0],\n[0,0,0.1235,0.2469,1,0]]") != std::string::npos);
  CHECK(json.find("\"t\":[0,0.123456]") != std::string::npos);
  CHECK(json.find("\"radius\":[0,0,0.25]") != std::string::npos);
  CHECK(json.find("\"pinned\":[1,0,0]") != std::string::npos);
  CHECK(json.find("\"springs\":[0,1,1,2]") != std::string::npos);
  CHECK(json.find("\"recorded_frames\":2") != std::string::npos);
  // Text inside a <script> element can neither end it nor change how it is
  // read: no '<' at all ("</script>", "<!--<script>"), each as \u003c
  CHECK(json.find('<') == std::string::npos);
  CHECK(json.find("three \\u003c/script> particles") != std::string::npos);
}

TEST_CASE(
    "player.html is the template with the run in place of its placeholder, and nothing outside it",
    "[unit][player]") {
  const OneFrame run;
  const fs::path folder = fresh_folder("page");
  std::string line;
  {
    OutputFolder out(folder);
    line = write_player(out, run.scene, run.frames, "three particles");
    CHECK_FALSE(fs::exists(folder / "player.html"));  // only on commit, with the other files
    out.commit();
  }
  CHECK(line == "player: " + (folder / "player.html").string() + " (1 frame)");
  const std::string page = read_text(folder / "player.html");
  const std::string template_text = read_text(player_template());
  REQUIRE_FALSE(template_text.empty());
  CHECK(page.size() > template_text.size());
  CHECK(page.find("/*STEPWISE_PLAYER_DATA*/") == std::string::npos);
  CHECK(page.find("const DATA = {\"title\":\"three particles\"") != std::string::npos);
  for (const char* outside : {"http:", "https:", "src=", "<link"}) {
    CAPTURE(outside);
    CHECK(page.find(outside) == std::string::npos);
  }
}

TEST_CASE(
    "without its template the player is left out and says why, and the other files still appear",
    "[unit][player]") {
  const OneFrame run;
  const fs::path folder = fresh_folder("missing");
  const fs::path missing = folder.parent_path() / "no-such-template.html";
  std::string line;
  {
    OutputFolder out(folder);
    out.open("trajectory.csv") << "t\n0\n";
    line = write_player(out, run.scene, run.frames, "three particles", {}, missing);
    out.commit();
  }
  CHECK(line == "player: not written, its template " + missing.string() + " cannot be read");
  CHECK(fs::exists(folder / "trajectory.csv"));
  CHECK_FALSE(fs::exists(folder / "player.html"));
}

TEST_CASE(
    "a scene too large for two frames within the budget shows every s-th particle, and says so",
    "[unit][player]") {
  // A 2000 x 2000 cloth wrote a 512 MB page: two frames of 4M particles are
  // 24M coordinates.  Here 40 particles in a row, a budget of 100 coordinates:
  // two frames of all of them are 160, so every 2nd particle is shown
  particles::Scene row;
  row.dimension = 2;
  for (int i = 0; i < 40; ++i) {
    row.particles.push_back({});
    row.particles.back().position = {0.1 * i, 0.0, 0.0};
    if (i > 0) row.springs.push_back({std::size_t(i - 1), std::size_t(i), 1.0, 0.1, 0.0});
  }
  row.springs.push_back({0, 2, 1.0, 0.2, 0.0});  // between two shown particles
  const auto system = particles::make_particle_system(row);
  PlayerFrames frames(*system, 100);
  CHECK(frames.particle_stride() == 2);
  CHECK(frames.shown_particles() == 20);
  std::vector<double> y(system->dimension());
  system->initial_state(y);
  for (int f = 0; f < 10; ++f) frames.record(0.1 * f, y);
  CHECK(frames.shown() * frames.shown_particles() * 2 <=
        100 + 2 * 20 * 2);  // within, or two frames
  CHECK(frames.positions(0).size() == 40);
  CHECK(frames.positions(0)[2] == 0.1 * 2);  // shown particle 1 is scene particle 2
  const std::string json = player_json(row, frames, "row");
  CHECK_THAT(json, Catch::Matchers::Contains("\"springs\":[0,1]"));  // the 0-2 spring, renumbered
  CHECK_THAT(json, Catch::Matchers::Contains("\"scene_particles\":40,\"particle_stride\":2"));
}
