// The `stepwise._stepwise` module: the registry's lists, the runs and the
// experiments, with keyword arguments named as the command line's flags.
// stepwise/__init__.py wraps what they return in result objects.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "experiments/data_paths.hpp"
#include "experiments/method_file.hpp"
#include "experiments/output/output_files.hpp"
#include "experiments/request.hpp"
#include "integrators/registry.hpp"
#include "python_errors.hpp"
#include "runs.hpp"
#include "systems/problem_registry.hpp"
#include "tables.hpp"
#include "version.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace stepwise::python {
namespace {

py::list methods() {
  py::list rows;
  for (const MethodEntry& entry : method_registry()) {
    const MethodInfo& m = entry.info;
    rows.append(py::dict(
        "name"_a = m.name, "family"_a = m.family,
        "order"_a = m.order ? py::object(py::int_(m.order)) : py::none(),
        "kind"_a = m.implicit ? "implicit" : "explicit", "step"_a = to_string(m.step_control),
        "needs"_a = m.needs_second_order ? "y = [x; v]"
                    : m.needs_jacobian   ? "Jacobian"
                                         : "-",
        "evals_per_step"_a =
            m.evaluations_per_step ? py::object(py::int_(m.evaluations_per_step)) : py::none(),
        "source"_a = m.source, "description"_a = m.description, "settings"_a = m.settings));
  }
  return rows;
}

py::dict problem_row(const std::string& name, const ReferenceProblem& p) {
  py::dict parameters;
  for (const ProblemParameter& q : p.parameters()) parameters[py::str(q.name)] = *q.value;
  return py::dict("name"_a = name, "n"_a = p.dimension(), "T"_a = p.default_end_time(),
                  "solution"_a = p.has_exact_solution() ? "exact"
                                 : p.reference_at_end() ? "reference at T"
                                                        : "reference solve",
                  "parameters"_a = parameters, "description"_a = p.description(),
                  "components"_a = p.component_names());
}

py::list problems() {
  py::list rows;
  for (const std::string& name : problem_names())
    rows.append(problem_row(name, *make_problem(name)));
  for (const std::string& name : shipped_ode_names())
    rows.append(problem_row("ode:" + name, *problem_by_name("ode:" + name)));
  return rows;
}

RunRequest run_request(const std::string& method, std::optional<double> dt,
                       std::optional<double> rtol, std::optional<double> atol,
                       std::map<std::string, std::string> settings, std::uint64_t max_steps,
                       std::uint64_t output_every, std::optional<double> frame_dt) {
  if (output_every == 0) throw UsageError("{output_every} must be >= 1");
  return {method, dt, rtol, atol, std::move(settings), max_steps, output_every, frame_dt};
}

}  // namespace

PYBIND11_MODULE(_stepwise, m) {
  register_errors(m);
  static char name[] = "python3 (import stepwise)";
  static char* argv[] = {name};
  set_command_line(1, argv);
  m.attr("__version__") = version;

  m.def("methods", &methods, "Every method by name, with the fields of `stepwise methods`.");
  m.def("problems", &problems,
        "The reference problems and shipped ODE files, with the fields of `stepwise problems`.");
  m.def("shelf", &shelf_method_names, "The shelf's method files, usable as table:NAME.");
  m.def("report_directory", [] { return report_directory(); });
  m.def("scene_directory", [] { return scene_directory(); });

  m.def(
      "solve_problem",
      [](const std::string& problem, const std::string& method, std::optional<double> dt,
         std::optional<double> rtol, std::optional<double> atol, std::optional<double> until,
         const std::map<std::string, double>& params, std::map<std::string, std::string> settings,
         std::optional<double> frame_dt, std::uint64_t output_every, std::uint64_t max_steps,
         py::object progress) {
        return solve_problem(problem,
                             run_request(method, dt, rtol, atol, std::move(settings), max_steps,
                                         output_every, frame_dt),
                             until, params, std::move(progress));
      },
      "problem"_a, "method"_a, "dt"_a = py::none(), "rtol"_a = py::none(), "atol"_a = py::none(),
      "until"_a = py::none(), "params"_a = std::map<std::string, double>{},
      "settings"_a = std::map<std::string, std::string>{}, "frame_dt"_a = py::none(),
      "output_every"_a = 1, "max_steps"_a = 100'000'000, "progress"_a = py::none());

  m.def(
      "solve_function",
      [](py::object f, py::object jac, const std::vector<double>& y0, double t0, double t1,
         const std::string& method, std::optional<double> dt, std::optional<double> rtol,
         std::optional<double> atol, std::map<std::string, std::string> settings,
         std::optional<double> frame_dt, std::uint64_t output_every, std::uint64_t max_steps,
         py::object progress) {
        return solve_function(std::move(f), std::move(jac), y0, t0, t1,
                              run_request(method, dt, rtol, atol, std::move(settings), max_steps,
                                          output_every, frame_dt),
                              std::move(progress));
      },
      "f"_a, "jac"_a, "y0"_a, "t0"_a, "t1"_a, "method"_a, "dt"_a = py::none(),
      "rtol"_a = py::none(), "atol"_a = py::none(),
      "settings"_a = std::map<std::string, std::string>{}, "frame_dt"_a = py::none(),
      "output_every"_a = 1, "max_steps"_a = 100'000'000, "progress"_a = py::none());

  m.def(
      "simulate_scene",
      [](const std::string& scene, bool is_text, const std::string& method,
         std::optional<double> dt, std::optional<double> rtol, std::optional<double> atol,
         std::optional<double> until, std::map<std::string, std::string> settings,
         std::optional<double> frame_dt, std::uint64_t output_every, py::object progress) {
        return simulate_scene(scene, is_text,
                              run_request(method, dt, rtol, atol, std::move(settings), 100'000'000,
                                          output_every, frame_dt),
                              until, std::move(progress));
      },
      "scene"_a, "is_text"_a, "method"_a, "dt"_a = py::none(), "rtol"_a = py::none(),
      "atol"_a = py::none(), "until"_a = py::none(),
      "settings"_a = std::map<std::string, std::string>{}, "frame_dt"_a = py::none(),
      "output_every"_a = 1, "progress"_a = py::none());

  m.def(
      "convergence_tables",
      [](const std::string& problem, const std::string& scene, std::vector<std::string> methods,
         std::optional<double> until, std::optional<double> dt_max, std::optional<double> dt_min,
         int points, double tol_max, double tol_min, int per_decade,
         const std::map<std::string, double>& params) {
        return convergence_tables(
            problem, scene, until, params,
            {std::move(methods), dt_max, dt_min, points, tol_max, tol_min, per_decade});
      },
      "problem"_a, "scene"_a, "methods"_a, "until"_a = py::none(), "dt_max"_a = py::none(),
      "dt_min"_a = py::none(), "points"_a = 9, "tol_max"_a = 1e-3, "tol_min"_a = 1e-11,
      "per_decade"_a = 1, "params"_a = std::map<std::string, double>{});

  m.def(
      "work_precision_tables",
      [](const std::string& problem, const std::string& scene, std::vector<std::string> methods,
         std::optional<double> until, double tol_max, double tol_min, int per_decade,
         std::optional<double> dt_max, std::optional<double> dt_min, int points, double min_seconds,
         const std::map<std::string, double>& params, std::map<std::string, std::string> settings) {
        WorkPrecisionSettings s;
        s.methods = std::move(methods);
        s.until = until;
        s.tol_max = tol_max;
        s.tol_min = tol_min;
        s.per_decade = per_decade;
        s.dt_max = dt_max;
        s.dt_min = dt_min;
        s.points = points;
        s.min_seconds = min_seconds;
        s.method_settings = std::move(settings);
        return work_precision_tables(problem, scene, params, s);
      },
      "problem"_a, "scene"_a, "methods"_a, "until"_a = py::none(), "tol_max"_a = 1e-2,
      "tol_min"_a = 1e-12, "per_decade"_a = 1, "dt_max"_a = py::none(), "dt_min"_a = py::none(),
      "points"_a = 11, "min_seconds"_a = 0.2, "params"_a = std::map<std::string, double>{},
      "settings"_a = std::map<std::string, std::string>{});

  m.def(
      "stability_tables",
      [](std::vector<std::string> methods, double k, double kdt_min, double kdt_max, int points) {
        StabilitySettings s;
        s.methods = std::move(methods);
        s.k = k;
        s.kdt_min = kdt_min;
        s.kdt_max = kdt_max;
        s.points = points;
        return stability_tables(s);
      },
      "methods"_a, "k"_a = 10.0, "kdt_min"_a = 0.1, "kdt_max"_a = 3.0, "points"_a = 30);

  m.def(
      "problem_stability_tables",
      [](const std::string& problem, std::vector<std::string> methods, int steps,
         const std::map<std::string, double>& params) {
        return problem_stability_tables(problem, params, {std::move(methods), steps});
      },
      "problem"_a, "methods"_a, "steps"_a = 200, "params"_a = std::map<std::string, double>{});

  m.def("step_limit_tables", &step_limit_tables, "scene"_a, "until"_a = py::none(), "methods"_a);
}

}  // namespace stepwise::python
