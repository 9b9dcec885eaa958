// solve and simulate for Python: one run, its states in memory as NumPy
// arrays (frames x components; frames x particles x dimension), its
// statistics as a dict.
#include "runs.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>

#include "experiments/request.hpp"
#include "experiments/simulate.hpp"
#include "experiments/solve.hpp"
#include "python_errors.hpp"
#include "python_system.hpp"

namespace py = pybind11;

namespace stepwise::python {
namespace {

// A NumPy array that owns `data` (moved, not copied), of this shape
py::array_t<double> owned(std::vector<double>&& data, std::vector<py::ssize_t> shape) {
  auto* held = new std::vector<double>(std::move(data));
  py::capsule free(held, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(shape, held->data(), free);
}

py::dict statistics(const SolveResult& result) {
  py::dict stats;
  for (const auto& [key, value] : statistics_rows(result)) stats[py::str(key)] = value;
  const SolveStatistics& s = result.statistics;
  // numbers as numbers
  stats["steps"] = s.steps;
  stats["rejected_steps"] = s.rejected_steps;
  stats["rhs_evals"] = s.rhs_evals;
  stats["jacobian_evals"] = s.jacobian_evals;
  stats["linear_solver_setups"] = s.linear_solver_setups;
  stats["linear_solves"] = s.linear_solves;
  stats["newton_iterations"] = s.newton_iterations;
  stats["newton_failures"] = s.newton_failures;
  stats["error_test_failures"] = s.error_test_failures;
  stats["split_steps"] = s.split_steps;
  stats["last_order"] = s.last_order;
  stats["last_step"] = s.last_step;
  stats["wall_seconds"] = s.wall_seconds;
  stats["t_reached"] = result.t_reached;
  return stats;
}

// Calls progress(fraction) at most every 0.2 s, with the GIL
class Progress {
 public:
  explicit Progress(py::object callback) : callback_(std::move(callback)) {}
  void operator()(double fraction) {
    if (callback_.is_none()) return;
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    callback_(fraction);
  }

 private:
  py::object callback_;
  std::chrono::steady_clock::time_point last_{};
};

// The states shown, kept as rows
struct Frames {
  std::vector<double> t, y;
  void operator()(double time, std::span<const double> state) {
    t.push_back(time);
    y.insert(y.end(), state.begin(), state.end());
  }
};

std::vector<double> output_times(double t0, double t1, std::optional<double> frame_dt) {
  if (!frame_dt) return {};
  std::vector<double> times = frame_times(t1 - t0, *frame_dt);
  for (double& t : times) t += t0;
  return times;
}

}  // namespace

py::dict solve_problem(const std::string& problem_name, const RunRequest& run,
                       std::optional<double> until, const std::map<std::string, double>& params,
                       py::object progress) {
  std::vector<std::string> notes;
  auto problem = problem_by_name(problem_name, params, &notes);
  const MethodEntry& method = method_by_name(run.method);
  const MethodRequest request{method.info.name, run.dt,       run.rtol,
                              run.atol,         run.settings, run.max_steps};
  const double T = require_positive("until", until.value_or(problem->default_end_time()));
  Frames frames;
  Progress report(std::move(progress));
  SolveOutcome outcome;
  {
    LongCall call;
    SolveOutput output{run.output_every, output_times(0.0, T, run.frame_dt),
                       [&](double t, std::span<const double> y) {
                         frames(t, y);
                         report(t / T);
                       }};
    outcome = run_solve(*problem, request, until, output);
  }
  const std::size_t n = problem->dimension(), rows = frames.t.size();
  py::dict out;
  out["t"] = owned(std::move(frames.t), {py::ssize_t(rows)});
  out["y"] = owned(std::move(frames.y), {py::ssize_t(rows), py::ssize_t(n)});
  out["status"] = to_string(outcome.result.status);
  out["message"] = outcome.result.message;
  out["stats"] = statistics(outcome.result);
  out["problem"] = outcome.problem;
  out["description"] = outcome.description;
  out["method"] = method.info.name;
  out["components"] = outcome.component_names;
  out["T"] = outcome.T;
  if (outcome.reference) {
    out["reference"] = outcome.reference->y;
    out["reference_source"] = outcome.reference->source;
    out["reference_error"] = outcome.reference->error;
    out["max_error"] = outcome.max_error;
    out["significant_digits"] = outcome.significant_digits;
  }
  py::dict invariants;
  for (const InvariantDrift& d : outcome.invariants)
    invariants[py::str(d.name)] =
        py::dict(py::arg("initial") = d.initial, py::arg("final") = d.final,
                 py::arg("largest_drift") = d.largest);
  out["invariants"] = invariants;
  notes.insert(notes.end(), outcome.warnings.begin(), outcome.warnings.end());
  out["warnings"] = notes;
  return out;
}

py::dict solve_function(py::object f, py::object jac, const std::vector<double>& y0, double t0,
                        double t1, const RunRequest& run, py::object progress) {
  const PythonSystem system(std::move(f), std::move(jac), y0.size());
  const MethodEntry& method = method_by_name(run.method);
  const MethodRequest request{method.info.name, run.dt,       run.rtol,
                              run.atol,         run.settings, run.max_steps};
  CheckedRequest checked = resolve_request(request, system, t0, t1);
  checked.options.output_every = run.output_every;
  checked.options.output_times = output_times(t0, t1, run.frame_dt);
  Frames frames;
  Progress report(std::move(progress));
  std::vector<double> y = y0;
  SolveResult result;
  {
    LongCall call;
    result = method.make()->integrate(system, t0, t1, y, checked.options,
                                      [&](double t, std::span<const double> state) {
                                        frames(t, state);
                                        report((t - t0) / (t1 - t0));
                                      });
  }
  const std::size_t n = y0.size(), rows = frames.t.size();
  py::dict out;
  out["t"] = owned(std::move(frames.t), {py::ssize_t(rows)});
  out["y"] = owned(std::move(frames.y), {py::ssize_t(rows), py::ssize_t(n)});
  out["status"] = to_string(result.status);
  out["message"] = result.message;
  out["stats"] = statistics(result);
  out["method"] = method.info.name;
  out["jacobian"] = system.has_analytic_jacobian() ? "jac(t, y)" : "forward differences";
  return out;
}

py::dict simulate_scene(const std::string& scene, bool is_text, const RunRequest& run,
                        std::optional<double> until, py::object progress) {
  SimulateRequest request;
  if (is_text) {
    request.scene = "scene";
    request.scene_text = scene;
  } else {
    request.scene = scene;
  }
  request.method = run.method;
  request.dt = run.dt;
  request.rtol = run.rtol;
  request.atol = run.atol;
  request.until = until;
  if (run.output_every != 1) request.output_every = run.output_every;
  request.frame_dt = run.frame_dt;
  request.settings = run.settings;
  request.quiet = true;
  request.write_files = false;
  std::vector<double> t, x, v, p, u;
  std::vector<double> kinetic, gravity, spring, collision, total;
  std::size_t particles = 0, D = 0;
  Progress report(std::move(progress));
  request.observe = [&](const particles::ParticleSystem& system, double time,
                        std::span<const double> y) {
    particles = system.particle_count();
    D = std::size_t(system.space_dimension());
    p.resize(particles * D);
    u.resize(particles * D);
    system.scene_state(y, p, u);
    t.push_back(time);
    x.insert(x.end(), p.begin(), p.end());
    v.insert(v.end(), u.begin(), u.end());
    const particles::Energy E = system.energy(y);
    kinetic.push_back(E.kinetic);
    gravity.push_back(E.gravity);
    spring.push_back(E.spring);
    collision.push_back(E.collision);
    total.push_back(E.total());
    if (until) report(time / *until);
  };
  SimulateOutcome outcome;
  {
    LongCall call;
    outcome = run_simulate(request);
  }
  const py::ssize_t frames = py::ssize_t(t.size());
  py::dict out;
  out["t"] = owned(std::move(t), {frames});
  out["x"] = owned(std::move(x), {frames, py::ssize_t(particles), py::ssize_t(D)});
  out["v"] = owned(std::move(v), {frames, py::ssize_t(particles), py::ssize_t(D)});
  py::dict energy;
  energy["kinetic"] = owned(std::move(kinetic), {frames});
  energy["gravity"] = owned(std::move(gravity), {frames});
  energy["spring"] = owned(std::move(spring), {frames});
  energy["collision"] = owned(std::move(collision), {frames});
  energy["total"] = owned(std::move(total), {frames});
  out["energy"] = energy;
  out["status"] = to_string(outcome.result.status);
  out["message"] = outcome.result.message;
  out["stats"] = statistics(outcome.result);
  out["method"] = outcome.method;
  out["effects"] = outcome.effects;
  out["warnings"] = outcome.warnings;
  return out;
}

}  // namespace stepwise::python
