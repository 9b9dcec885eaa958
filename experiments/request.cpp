#include "request.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "data_paths.hpp"
#include "method_file.hpp"
#include "systems/nearest_name.hpp"
#include "systems/ode_file.hpp"
#include "systems/problem_registry.hpp"

namespace stepwise {
namespace {

std::string unknown_message(const char* kind, const std::string& name,
                            const std::vector<std::string>& known) {
  std::string message = std::string("unknown ") + kind + " '" + name + "'";
  const std::string near = nearest_name(name, known);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  message += "; see 'stepwise ";
  message += kind;
  message += "s'";
  return message;
}

}  // namespace

void refuse_name(std::string message, const std::string& key, const std::vector<std::string>& known,
                 const std::string& list_label) {
  const std::string near = nearest_name(key, known);
  if (!near.empty()) message += " (did you mean '" + near + "'?)";
  if (!known.empty()) message += "; " + list_label;
  for (const std::string& name : known) message += " " + name;
  throw UsageError(message);
}

const MethodEntry& method_by_name(const std::string& name) {
  try {
    if (names_method_file(name)) {
      try {
        return find_method(name);  // read before
      } catch (const UnknownMethod&) {
        return method_from_file(name);
      }
    }
    return find_method(name);
  } catch (const UnknownMethod& e) {
    throw UsageError(unknown_message("method", name, e.known()));
  }
}

std::vector<std::string> shipped_ode_names() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& file : std::filesystem::directory_iterator(ode_directory(), error))
    if (file.path().extension() == ".toml") names.push_back(file.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

std::unique_ptr<ReferenceProblem> problem_from_file(const std::string& name,
                                                    std::vector<std::string>& notes) {
  std::filesystem::path path = name;
  if (name.starts_with("ode:")) {
    const std::string shipped = name.substr(4);
    path = ode_directory() / (shipped + ".toml");
    std::error_code error;
    if (shipped.find('/') != std::string::npos || !std::filesystem::is_regular_file(path, error)) {
      std::string message = "no ODE file '" + shipped + "' in " + ode_directory().string();
      if (const std::string near = nearest_name(shipped, shipped_ode_names()); !near.empty())
        message += " (did you mean 'ode:" + near + "'?)";
      throw UsageError(message + "; see 'stepwise problems'");
    }
  }
  return read_ode_file(path, notes);
}

bool names_ode_file(const std::string& name) {
  if (name.starts_with("ode:")) return true;
  std::error_code error;
  return name.size() > 5 && name.ends_with(".toml") &&
         std::filesystem::is_regular_file(name, error);
}

}  // namespace

std::unique_ptr<ReferenceProblem> problem_by_name(const std::string& name,
                                                  const std::map<std::string, double>& parameters,
                                                  std::vector<std::string>* notes) {
  std::unique_ptr<ReferenceProblem> problem;
  if (names_ode_file(name)) {
    std::vector<std::string> found;
    problem = problem_from_file(name, found);
    if (notes) notes->insert(notes->end(), found.begin(), found.end());
  } else {
    try {
      problem = make_problem(name);
    } catch (const UnknownProblem& e) {
      std::string message = unknown_message("problem", name, e.known());
      if (name.ends_with(".toml")) message = "no ODE file '" + name + "' (" + message + ")";
      throw UsageError(message);
    }
  }
  for (const auto& [key, value] : parameters) {
    try {
      problem->set_parameter(key, value);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  return problem;
}

CheckedRequest resolve_request(const MethodRequest& request, const OdeSystem& system, double t0,
                               double t_end) {
  CheckedRequest checked;
  checked.method = &method_by_name(request.method);
  SolveOptions& options = checked.options;
  options.dt = request.dt;
  options.rtol = request.rtol;
  options.atol = request.atol;
  options.settings = request.settings;
  options.max_steps = request.max_steps;
  try {
    checked.mode = check_request(checked.method->info, system, t0, t_end, options);
  } catch (const UnknownSetting& e) {
    const std::string message = "method '" + request.method + "' has no setting '" + e.key() + "'";
    if (e.known().empty()) throw UsageError(message + " (it takes none)");
    refuse_name(message, e.key(), e.known(), "its settings are");
  }
  return checked;
}

void check_settings_taken(const std::vector<std::string>& methods,
                          const std::map<std::string, std::string>& settings) {
  std::vector<std::string> taken;
  std::string names;
  for (const std::string& method : methods) {
    names += (names.empty() ? "" : ", ") + method;
    for (const std::string& known : method_by_name(method).info.settings)
      if (std::find(taken.begin(), taken.end(), known) == taken.end()) taken.push_back(known);
  }
  for (const auto& [key, value] : settings)
    if (std::find(taken.begin(), taken.end(), key) == taken.end())
      refuse_name("none of the methods " + names + " takes the setting '" + key + "'", key, taken,
                  "their settings are");
}

std::vector<double> frame_times(double T, double frame_dt) {
  require_positive("frame_dt", frame_dt);
  constexpr double max_frames = 1e6;
  const double frames = std::floor(T / frame_dt) + 2.0;
  if (frames > max_frames) {
    std::ostringstream out;
    out << "{frame_dt} " << frame_dt << " gives " << frames << " frames over [0, " << T
        << "], more than the limit of " << max_frames;
    throw UsageError(out.str());
  }
  std::vector<double> times;
  for (std::size_t k = 0;; ++k) {
    const double t = double(k) * frame_dt;
    if (t >= T * (1.0 - 1e-12)) break;  // T itself comes last, not a sliver before it
    times.push_back(t);
  }
  times.push_back(T);
  return times;
}

double require_positive(const char* parameter, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream out;
    out << "{" << parameter << "} must be finite and > 0, not " << value;
    throw UsageError(out.str());
  }
  return value;
}

void require_steps_within(const char* parameter, double T, double dt, double max_steps) {
  if (T / dt > max_steps) {
    std::ostringstream out;
    out << "{" << parameter << "} " << dt << " over T = " << T << " takes " << T / dt
        << " steps, more than the " << max_steps << " allowed; give a larger {" << parameter << "}";
    throw UsageError(out.str());
  }
}

}  // namespace stepwise
