#pragma once
// The experiments for Python (tables.cpp), each written as the command line
// writes it, into a private temporary folder that is read back and removed:
// the same tables, to the digit, returned as {file name: text}.

#include <pybind11/pybind11.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/convergence.hpp"
#include "experiments/problem_stability.hpp"
#include "experiments/stability.hpp"
#include "experiments/step_limit.hpp"
#include "experiments/work_precision.hpp"

namespace stepwise::python {

// On a problem (a name, an ODE file) or a scene (a path), the other empty.
pybind11::dict convergence_tables(const std::string& problem, const std::string& scene,
                                  std::optional<double> until,
                                  const std::map<std::string, double>& params,
                                  const ConvergenceSettings& settings);
pybind11::dict work_precision_tables(const std::string& problem, const std::string& scene,
                                     const std::map<std::string, double>& params,
                                     const WorkPrecisionSettings& settings);
pybind11::dict stability_tables(const StabilitySettings& settings);
pybind11::dict problem_stability_tables(const std::string& problem,
                                        const std::map<std::string, double>& params,
                                        const ProblemStabilitySettings& settings);
pybind11::dict step_limit_tables(const std::string& scene, std::optional<double> until,
                                 const std::vector<std::string>& methods);

}  // namespace stepwise::python
