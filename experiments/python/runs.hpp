#pragma once
// One run for Python (runs.cpp): a reference problem or ODE file by name, a
// Python right-hand side, or a particle scene.

#include <pybind11/pybind11.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace stepwise::python {

// What every run takes: its method and step control, and which states it keeps.
struct RunRequest {
  std::string method;
  std::optional<double> dt, rtol, atol;
  std::map<std::string, std::string> settings;
  std::uint64_t max_steps = 100'000'000;
  std::uint64_t output_every = 1;
  std::optional<double> frame_dt;
};

pybind11::dict solve_problem(const std::string& problem, const RunRequest& run,
                             std::optional<double> until,
                             const std::map<std::string, double>& params,
                             pybind11::object progress);

pybind11::dict solve_function(pybind11::object f, pybind11::object jac,
                              const std::vector<double>& y0, double t0, double t1,
                              const RunRequest& run, pybind11::object progress);

// `scene` is a path, or TOML text when is_text.
pybind11::dict simulate_scene(const std::string& scene, bool is_text, const RunRequest& run,
                              std::optional<double> until, pybind11::object progress);

}  // namespace stepwise::python
