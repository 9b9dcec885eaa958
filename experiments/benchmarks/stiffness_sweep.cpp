#include "stiffness_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

#include "experiments/output/output_files.hpp"
#include "experiments/request.hpp"
#include "experiments/step_limit.hpp"
#include "integrators/linear/shifted_linear_solver.hpp"
#include "integrators/registry.hpp"
#include "systems/particles/generators.hpp"
#include "systems/particles/particle_system.hpp"

namespace stepwise::benchmarks {

particles::Scene stiff_cloth(std::size_t N, double k) {
  particles::Scene scene;
  scene.name = "stiff cloth";
  scene.dimension = 3;
  scene.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  particles::ClothSpec cloth;
  cloth.rows = cloth.columns = N;
  cloth.edge_u = Eigen::Vector3d::UnitX();
  cloth.edge_v = Eigen::Vector3d::UnitZ();
  cloth.mass = 0.01;
  cloth.k = k;
  cloth.k_shear = 0.4 * k;
  cloth.c = 0.5;
  cloth.pinned = {{0, 0}, {0, N - 1}};
  particles::add_cloth(scene, cloth);
  return scene;
}

std::string shortest(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

namespace {

// A quote inside a quoted CSV field is doubled (RFC 4180)
std::string csv_quoted(const std::string& text) {
  std::string quoted;
  for (const char c : text) {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted;
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// A sweep's method: "name" or "name key=value"
struct NamedRun {
  std::string name;
  std::map<std::string, std::string> settings;
};
NamedRun parse_run(const std::string& label) {
  const auto space = label.find(' ');
  if (space == std::string::npos) return {label, {}};
  const std::string setting = label.substr(space + 1);
  const auto equals = setting.find('=');
  if (equals == std::string::npos)
    throw UsageError("a sweep run's setting needs key=value: " + label);
  return {label.substr(0, space), {{setting.substr(0, equals), setting.substr(equals + 1)}}};
}

// The median wall time of `repeats` runs of method at dt over [0, until]
SweepRow timed_run(const particles::ParticleSystem& system, const std::vector<double>& y0,
                   const std::string& method, double dt, double until, int repeats) {
  SweepRow row;
  row.method = method;
  row.dt = dt;
  std::vector<double> walls;
  const NamedRun run = parse_run(method);
  SolveOptions options;
  options.dt = dt;
  options.largest_magnitude = system.largest_finite_magnitude();
  options.settings = run.settings;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> y = y0;
    const auto integrator = make_method(run.name);
    const Clock::time_point start = Clock::now();
    const SolveResult result = integrator->integrate(system, 0.0, until, y, options);
    walls.push_back(seconds_since(start));
    row.steps = result.statistics.steps;
  }
  row.wall_seconds = median(walls);
  return row;
}

}  // namespace

std::vector<SweepRow> run_stiffness_sweep(const SweepSettings& settings, std::ostream& progress) {
  std::vector<SweepRow> rows;
  for (const double k : settings.stiffnesses) {
    const auto system = particles::make_particle_system(stiff_cloth(settings.cloth, k));
    std::vector<double> y0(system->dimension());
    system->initial_state(y0);
    for (const std::string& method : settings.explicit_methods) {
      // Down the ladder to the first stable step (else its last, unstable)
      double dt = settings.implicit_dt;
      std::string why = instability(*system, y0, method, dt, settings.until);
      for (int j = 1; j <= 16 && !why.empty(); ++j) {
        dt *= 0.5;
        why = instability(*system, y0, method, dt, settings.until);
      }
      SweepRow row = timed_run(*system, y0, method, dt, settings.until, settings.repeats);
      row.k = k;
      row.instability = why;
      progress << "  k " << k << "  " << method << "  dt " << dt << "  " << row.wall_seconds << " s"
               << (why.empty() ? "" : "  (" + why + ")") << std::endl;
      rows.push_back(row);
    }
    for (const std::string& method : settings.implicit_methods) {
      const NamedRun run = parse_run(method);
      const int repeats = run.name == "backward-euler" ? 1 : settings.repeats;
      SweepRow row = timed_run(*system, y0, method, settings.implicit_dt, settings.until, repeats);
      row.k = k;
      row.instability =
          instability(*system, y0, run.name, settings.implicit_dt, settings.until, run.settings);
      progress << "  k " << k << "  " << method << "  dt " << settings.implicit_dt << "  "
               << row.wall_seconds << " s"
               << (row.instability.empty() ? "" : "  (" + row.instability + ")") << std::endl;
      rows.push_back(row);
    }
  }
  return rows;
}

namespace {
bool is_explicit(const std::string& label) {
  return !method_by_name(parse_run(label).name).info.implicit;
}
}  // namespace

double crossover_stiffness(const std::vector<SweepRow>& rows, bool require_stable,
                           const std::string& method) {
  std::vector<double> ks;
  for (const SweepRow& r : rows)
    if (std::find(ks.begin(), ks.end(), r.k) == ks.end()) ks.push_back(r.k);
  std::sort(ks.begin(), ks.end());
  for (const double k : ks) {
    double fastest_explicit = std::numeric_limits<double>::infinity(),
           linearized = fastest_explicit;
    for (const SweepRow& r : rows) {
      if (r.k != k) continue;
      if (r.method == method && (r.instability.empty() || !require_stable))
        linearized = r.wall_seconds;
      else if (is_explicit(r.method) && r.instability.empty())
        fastest_explicit = std::min(fastest_explicit, r.wall_seconds);
    }
    if (linearized < fastest_explicit) return k;
  }
  return 0.0;
}

void write_sweep(const std::vector<SweepRow>& rows, const SweepSettings& settings,
                 const std::string& folder_path) {
  OutputFolder folder(folder_path);
  std::ostream& out = folder.open("stiffness_sweep.csv");
  out.precision(17);
  out << "k,method,dt,steps,wall_seconds,stable,instability\n";
  for (const SweepRow& r : rows)
    out << r.k << ',' << r.method << ',' << r.dt << ',' << r.steps << ',' << r.wall_seconds << ','
        << (r.instability.empty() ? "true" : "false") << ",\"" << csv_quoted(r.instability)
        << "\"\n";
  Provenance provenance{"stiffness_sweep", command_line(), {}, {}};
  provenance.parameters = {
      {"scene", "the stiff cloth, " + std::to_string(settings.cloth) + " x " +
                    std::to_string(settings.cloth) + ", 10 g particles, shear 0.4 k"},
      {"until", shortest(settings.until)},
      {"implicit_dt", shortest(settings.implicit_dt)},
      {"repeats", std::to_string(settings.repeats)},
      {"explicit_dt", "the largest stable of 1e-2 / 2^j, j = 0 ... 16"},
      {"criterion",
       "stable: the run neither diverges nor fails and its total energy stays "
       "below E(0) + 10 S(0) (step_limit.hpp)"}};
  provenance.results = {
      {"crossover_k", shortest(crossover_stiffness(rows, true))},
      {"crossover_k_unstable_allowed", shortest(crossover_stiffness(rows, false))},
      {"crossover_k_definite_jacobian",
       shortest(crossover_stiffness(rows, true, "linearized-backward-euler jacobian=definite"))}};
  write_provenance(folder, provenance);
  folder.commit();
}

StepProfile profile_linearized_step(std::size_t N, double k, double dt, bool definite) {
  const auto system = particles::make_particle_system(stiff_cloth(N, k));
  std::vector<double> y(system->dimension()), f(y.size()), x(y.size());
  system->initial_state(y);
  SolveOptions options;
  options.dt = dt;
  options.settings["jacobian"] = definite ? "definite" : "exact";
  // A few steps of motion first: the springs stretched and turned
  make_method("linearized-backward-euler")->integrate(*system, 0.0, 5 * dt, y, options);
  ShiftedLinearSolver solver;
  solver.prepare(*system, options);
  SparseMatrixCsr J;
  const auto time = [](auto&& part) {
    std::vector<double> ms;
    for (int r = 0; r < 5; ++r) {
      const Clock::time_point start = Clock::now();
      part();
      ms.push_back(1e3 * seconds_since(start));
    }
    return median(ms);
  };
  StepProfile p;
  p.derivative = time([&] { system->derivative(5 * dt, y, f); });
  p.jacobian = time([&] {
    if (definite)
      system->definite_sparse_jacobian(5 * dt, y, J);
    else
      system->sparse_jacobian(5 * dt, y, J);
  });
  // factor() evaluates J, assembles the velocity system and factors it
  p.factor = time([&] { solver.factor(*system, 5 * dt, y, dt); }) - p.jacobian;
  p.solve = time([&] { solver.solve(f, x); });
  p.solver = solver.description();
  // A whole step, from ten in one run (the first one orders the unknowns)
  std::vector<double> y_step = y;
  p.whole = 0.1 * time([&] {
              y_step = y;
              make_method("linearized-backward-euler")
                  ->integrate(*system, 5 * dt, 15 * dt, y_step, options);
            });
  return p;
}

}  // namespace stepwise::benchmarks
