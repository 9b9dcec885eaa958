#include "simulate.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "output/output_files.hpp"
#include "output/player.hpp"
#include "output/progress.hpp"
#include "request.hpp"
#include "systems/particles/particle_system.hpp"
#include "systems/particles/scene_reader.hpp"
#include "systems/particles/scene_warnings.hpp"
#include "version.hpp"
#include "work_precision.hpp"

namespace stepwise {
namespace {

using particles::ParticleSystem;

// The request completed from the scene's [simulation] table and the
// defaults, and checked
struct Settings {
  CheckedRequest run;
  double until = 0.0;
};

Settings settle(const SimulateRequest& request, const particles::Scene& scene,
                const ParticleSystem& system) {
  const particles::SimulationSettings& s = scene.simulation;
  MethodRequest asked;
  asked.method = request.method.value_or(s.method.value_or("rk4"));
  const MethodEntry* entry = nullptr;
  try {
    entry = &method_by_name(asked.method);
  } catch (const UsageError& e) {
    if (request.method || !s.method) throw;
    throw UsageError(s.method_origin + ": [simulation] " + e.message());
  }
  const MethodInfo& info = entry->info;
  // The step as given on the command line; else the scene's values that fit
  // the method: its dt for a method that takes one, else its tolerances
  asked.dt = request.dt;
  asked.rtol = request.rtol;
  asked.atol = request.atol;
  if (!asked.dt && !asked.rtol && !asked.atol) {
    if (info.takes_dt() && s.dt) {
      asked.dt = s.dt;
    } else if (info.takes_tolerances()) {
      asked.rtol = s.rtol;
      asked.atol = s.atol;
    }
    if (!asked.dt && info.step_control == StepControl::fixed)
      throw UsageError("method '" + info.name +
                       "' takes a fixed step: give {dt} (or dt in [simulation])");
    if (!asked.dt && !asked.rtol && !asked.atol && info.step_control == StepControl::either)
      throw UsageError("method '" + info.name +
                       "' takes a fixed step or tolerances: give {dt} or "
                       "{rtol}/{atol} (or dt, rtol, atol in [simulation])");
  } else if (!asked.dt && info.takes_tolerances()) {
    // One tolerance on the command line, the other may come from the scene
    if (!asked.rtol) asked.rtol = s.rtol;
    if (!asked.atol) asked.atol = s.atol;
  }
  asked.settings = request.settings;
  const std::optional<double> until = request.until ? request.until : s.until;
  if (!until) throw UsageError("give {until} (or until in [simulation])");
  Settings settings;
  settings.until = require_positive("until", *until);
  settings.run = resolve_request(asked, system, 0.0, settings.until);
  // Beyond this magnitude the scene's energies are not finite: diverged
  settings.run.options.largest_magnitude = system.largest_finite_magnitude();
  std::vector<double> y0(system.dimension());
  system.initial_state(y0);
  for (const double v : y0)
    if (!(std::abs(v) <= system.largest_finite_magnitude()))
      throw UsageError("the scene's coordinates (up to " + std::to_string(std::abs(v)) +
                       ") are too large for its masses and stiffnesses: its energies would "
                       "overflow");
  settings.run.options.output_every = request.output_every.value_or(s.output_every.value_or(1));
  if (settings.run.options.output_every == 0) throw UsageError("{output_every} must be >= 1");
  if (request.frame_dt) {
    if (request.output_every) throw UsageError("give {output_every} or {frame_dt}, not both");
    settings.run.options.output_every = 1;
    settings.run.options.output_times = frame_times(settings.until, *request.frame_dt);
  }
  return settings;
}

// Shortest round-trip text of x
void append(std::string& line, double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  line.append(buffer, end);
}

// The observer: one frame of every particle, and one energy row, per output
class FrameWriter {
 public:
  // Without streams (a run that writes no files) it only follows the energy.
  FrameWriter(const ParticleSystem& system, std::ostream* trajectory, std::ostream* energy)
      : system_(system),
        trajectory_(trajectory),
        energy_(energy),
        p_(system.space_dimension() * system.particle_count()),
        v_(p_.size()) {
    const bool three = system.space_dimension() == 3;
    if (trajectory_)
      *trajectory_ << (three ? "t,particle,x,y,z,vx,vy,vz\n" : "t,particle,x,y,vx,vy\n");
    if (energy_)
      *energy_ << "t,kinetic,gravity,spring,collision,total," << (three ? "px,py,pz\n" : "px,py\n");
  }

  void operator()(double t, std::span<const double> y) {
    ++frames_;
    if (!trajectory_) {
      highest_energy_ = std::max(highest_energy_, system_.energy(y).total());
      return;
    }
    const std::size_t D = std::size_t(system_.space_dimension());
    system_.scene_state(y, p_, v_);
    for (std::size_t i = 0; i < system_.particle_count(); ++i) {
      line_.clear();
      append(line_, t);
      line_ += ',';
      line_ += std::to_string(i);
      for (const std::vector<double>* q : {&p_, &v_})
        for (std::size_t k = 0; k < D; ++k) {
          line_ += ',';
          append(line_, (*q)[D * i + k]);
        }
      line_ += '\n';
      *trajectory_ << line_;
      trajectory_bytes_ += static_cast<double>(line_.size());
    }
    const particles::Energy E = system_.energy(y);
    highest_energy_ = std::max(highest_energy_, E.total());
    const Eigen::Vector3d P = system_.momentum(y);
    line_.clear();
    append(line_, t);
    for (const double x : {E.kinetic, E.gravity, E.spring, E.collision, E.total()}) {
      line_ += ',';
      append(line_, x);
    }
    for (std::size_t k = 0; k < D; ++k) {
      line_ += ',';
      append(line_, P[Eigen::Index(k)]);
    }
    line_ += '\n';
    *energy_ << line_;
  }

  std::size_t frames() const { return frames_; }
  double highest_energy() const { return highest_energy_; }
  double trajectory_bytes() const { return trajectory_bytes_; }

 private:
  const ParticleSystem& system_;
  std::ostream* trajectory_;
  std::ostream* energy_;
  std::vector<double> p_, v_;
  std::string line_;
  std::size_t frames_ = 0;
  double highest_energy_ = -std::numeric_limits<double>::infinity();
  double trajectory_bytes_ = 0.0;
};

// trajectory.csv beyond this is worth a warning
constexpr double large_trajectory_bytes = 100e6;

// "N MB"
std::string megabytes(double bytes) {
  std::ostringstream out;
  out.precision(3);
  out << bytes / 1e6 << " MB";
  return out.str();
}

// The output_every that keeps `bytes` (written at output_every = every) near the limit
std::uint64_t thinning(double bytes, std::uint64_t every) {
  return static_cast<std::uint64_t>(
      std::ceil(bytes / large_trajectory_bytes * static_cast<double>(every)));
}

std::string json_number(double x) {
  std::string text;
  append(text, x);
  return text;
}

void write_summary(std::ostream& out, const SimulateRequest& request, const ParticleSystem& system,
                   const Settings& settings, const SimulateOutcome& outcome) {
  const SolveResult& r = outcome.result;
  const SolveStatistics& s = r.statistics;
  out << "{\n  \"experiment\": \"simulate\""
      << ",\n  \"command\": " << json_string(command_line())
      << ",\n  \"version\": " << json_string(version)
      << ",\n  \"scene\": " << json_string(request.scene.string())
      << ",\n  \"status\": " << json_string(to_string(r.status))
      << ",\n  \"message\": " << json_string(r.message)
      << ",\n  \"t_end\": " << json_number(settings.until)
      << ",\n  \"t_end_reached\": " << json_number(r.t_reached) << ",\n  \"steps\": " << s.steps
      << ",\n  \"rejected_steps\": " << s.rejected_steps << ",\n  \"rhs_evals\": " << s.rhs_evals
      << ",\n  \"jacobian_evals\": " << s.jacobian_evals
      << ",\n  \"jacobian_source\": " << json_string(s.jacobian_source)
      << ",\n  \"newton_iterations\": " << s.newton_iterations
      << ",\n  \"linear_solves\": " << s.linear_solves << ",\n  \"split_steps\": " << s.split_steps
      << ",\n  \"wall_seconds\": " << json_number(s.wall_seconds)
      << ",\n  \"write_seconds\": " << json_number(outcome.write_seconds)
      << ",\n  \"method\": " << json_string(outcome.method);
  out << ",\n  \"step_control\": " << json_string(to_string(settings.run.mode));
  if (settings.run.options.dt)
    out << ",\n  \"dt\": " << json_number(*settings.run.options.dt);
  else
    out << ",\n  \"rtol\": " << json_number(relative_tolerance(settings.run.options))
        << ",\n  \"atol\": " << json_number(absolute_tolerance(settings.run.options));
  out << ",\n  \"settings\": {";
  for (auto it = settings.run.options.settings.begin(); it != settings.run.options.settings.end();
       ++it)
    out << (it == settings.run.options.settings.begin() ? "" : ", ") << json_string(it->first)
        << ": " << json_string(it->second);
  out << "},\n  \"output_every\": " << settings.run.options.output_every
      << ",\n  \"frames\": " << outcome.frames << ",\n  \"effects\": [";
  for (std::size_t i = 0; i < outcome.effects.size(); ++i)
    out << (i ? ", " : "") << json_string(outcome.effects[i]);
  out << "],\n  \"warnings\": [";
  for (std::size_t i = 0; i < outcome.warnings.size(); ++i)
    out << (i ? ", " : "")
        << json_string(UsageError::spelled(
               outcome.warnings[i], [](std::string_view name) { return std::string(name); }));
  out << "],\n  \"threads\": " << system.threads()
      << ",\n  \"dimension\": " << system.space_dimension()
      << ",\n  \"particles\": " << system.particle_count()
      << ",\n  \"free_particles\": " << system.free_particle_count() << "\n}\n";
}

}  // namespace

SimulateOutcome run_simulate(const SimulateRequest& request) {
  // Check everything before the output folder exists
  const particles::Scene scene =
      request.scene_text ? particles::read_scene_text(*request.scene_text, request.scene.string())
                         : particles::read_scene_file(request.scene);
  const std::unique_ptr<ParticleSystem> system =
      particles::make_particle_system(scene, {.threads = request.threads});
  const Settings settings = settle(request, scene, *system);

  SimulateOutcome outcome;
  const auto warn = [&](const std::string& warning) {
    outcome.warnings.push_back(warning);
    if (request.warn) request.warn(warning);
  };
  for (const std::string& warning : particles::scene_warnings(scene, *system)) warn(warning);
  const SolveOptions& options = settings.run.options;
  if (options.dt) {
    // The size of trajectory.csv, known before the run: about 19 bytes a number
    const double frames =
        options.output_times.empty()
            ? std::ceil(settings.until / *options.dt) / static_cast<double>(options.output_every) +
                  2.0
            : static_cast<double>(options.output_times.size());
    const double bytes = frames * static_cast<double>(system->particle_count()) *
                         (1.0 + 2.0 * system->space_dimension()) * 19.0;
    if (bytes > large_trajectory_bytes)
      warn("trajectory.csv will be about " + megabytes(bytes) + ": {output_every} " +
           std::to_string(thinning(bytes, options.output_every)) + " keeps it near 100 MB");
  }
  outcome.method = settings.run.method->info.name;
  outcome.effects = system->effects();
  std::optional<OutputFolder> folder;
  if (request.write_files) {
    folder.emplace(request.out);
    outcome.folder = folder->path();
  }
  FrameWriter frames(*system, folder ? &folder->open("trajectory.csv") : nullptr,
                     folder ? &folder->open("energy.csv") : nullptr);
  std::vector<double> y(system->dimension());
  system->initial_state(y);
  const double E0 = system->energy(y).total(), scale = system->energy_scale(y);
  PlayerFrames player(*system);
  const std::unique_ptr<Integrator> integrator = settings.run.method->make();
  Progress progress(1, request.quiet);
  progress.start("simulate " + request.scene.filename().string() + " (" +
                 settings.run.method->info.name + ")");
  std::chrono::steady_clock::duration writing{};
  outcome.result = integrator->integrate(*system, 0.0, settings.until, y, options,
                                         [&](double t, std::span<const double> y_n) {
                                           const auto start = std::chrono::steady_clock::now();
                                           frames(t, y_n);
                                           if (folder) player.record(t, y_n);
                                           if (request.observe) request.observe(*system, t, y_n);
                                           progress.advance(t / settings.until);
                                           writing += std::chrono::steady_clock::now() - start;
                                         });
  progress.finish();
  outcome.write_seconds = std::chrono::duration<double>(writing).count();
  outcome.result.statistics.wall_seconds =
      std::max(0.0, outcome.result.statistics.wall_seconds - outcome.write_seconds);
  outcome.frames = frames.frames();
  // Warnings only the run shows
  if (frames.highest_energy() > E0 + 10.0 * std::max(scale, 1e-9)) {
    std::ostringstream out;
    out.precision(3);
    out << "the total energy grew from " << E0 << " J to " << frames.highest_energy()
        << " J, more than 10 times the " << scale
        << " J the scene has to exchange, with no energy input: the method adds energy (try "
           "a smaller {dt} or another method)";
    // A step made of the Jacobian, with no Newton iteration after it (the
    // linearized method), takes its growth from the terms of compressed
    // springs, which make the velocity system indefinite; the definite form
    // drops them
    const MethodInfo& info = settings.run.method->info;
    const auto jacobian = options.settings.find("jacobian");
    if (info.takes_setting("jacobian") && !info.takes_setting("newton_rtol") &&
        system->has_definite_jacobian() &&
        (jacobian == options.settings.end() || jacobian->second != "definite"))
      out << "; its step is built from the Jacobian, in which compressed springs can make it "
             "gain energy: the setting jacobian=definite leaves their terms out";
    warn(out.str());
  }
  if (!options.dt && frames.trajectory_bytes() > large_trajectory_bytes)
    warn("trajectory.csv is " + megabytes(frames.trajectory_bytes()) + ": {output_every} " +
         std::to_string(thinning(frames.trajectory_bytes(), options.output_every)) +
         " keeps it near 100 MB");
  if (!folder) return outcome;
  outcome.player = write_player(
      *folder, scene, player, request.scene.filename().string() + ", " + outcome.method,
      {to_string(outcome.result.status), outcome.result.message, outcome.result.t_reached});
  write_summary(folder->open("summary.json"), request, *system, settings, outcome);
  folder->commit();
  return outcome;
}

}  // namespace stepwise
