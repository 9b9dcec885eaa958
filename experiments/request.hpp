#pragma once
// What a user asks for, checked in one place before any work, whoever asks
// (the command line, a scene's [simulation] table, a program or a notebook):
// methods and problems by name, with the nearest known name when there is
// none, and a method's request (its step control, settings and step budget)
// turned into the options of a run.  Mistakes are UsageError (exit status 2
// on the command line), whose messages name parameters in braces ({dt},
// {dt_min}) for each front end to spell its own way.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../integrators/registry.hpp"
#include "../systems/reference_problem.hpp"

namespace stepwise {

// The method of that name; UsageError with the nearest name if there is none.
const MethodEntry& method_by_name(const std::string& name);

// The reference problem of that name with its parameters set; UsageError
// for an unknown problem or parameter (with the nearest name) or a bad value.
// A name that is an existing "x.toml" file, or "ode:NAME" for a shipped one
// (ode_directory()), is read as an ODE file (systems/ode_file.hpp;
// OdeFileError FILE:LINE:COLUMN), its notes and warnings appended to `notes`.
std::unique_ptr<ReferenceProblem> problem_by_name(
    const std::string& name, const std::map<std::string, double>& parameters = {},
    std::vector<std::string>* notes = nullptr);

// The shipped ODE files' names ("lotka-volterra", ...), sorted.
std::vector<std::string> shipped_ode_names();

// What is asked of one method for one run.
struct MethodRequest {
  std::string method;
  std::optional<double> dt, rtol, atol;
  std::map<std::string, std::string> settings;  // linear_solver = klu, max_order = 3
  std::uint64_t max_steps = 100'000'000;
};

// A request checked against its method and system.
struct CheckedRequest {
  const MethodEntry* method = nullptr;
  StepControl mode = StepControl::fixed;  // how the run steps: fixed or adaptive
  SolveOptions options;
};

// The method found, then check_request (integrator.hpp) on what the request
// gives: UsageError (with the nearest setting name for a misspelt one) or
// MissingCapability before any step.
CheckedRequest resolve_request(const MethodRequest& request, const OdeSystem& system, double t0,
                               double t_end);

// UsageError for a setting that none of `methods` takes, with the nearest
// one they do.
void check_settings_taken(const std::vector<std::string>& methods,
                          const std::map<std::string, std::string>& settings);

// A value that must be finite and > 0: returned, else UsageError naming {parameter}.
double require_positive(const char* parameter, double value);

// A fixed step dt over an interval of length T takes T/dt steps; more than
// max_steps (a mistyped 1e-30, say) is refused before any work or overflow.
void require_steps_within(const char* parameter, double T, double dt, double max_steps = 1e8);

// Evenly spaced output times on [0, T]: k frame_dt for k = 0, 1, ... (from
// k, never summed), and T itself; UsageError for a frame_dt that is not
// positive or gives more than 10^6 frames.
std::vector<double> frame_times(double T, double frame_dt);

// "unknown setting 'x'" with " (did you mean 'y'?)" and "; LABEL a b c" added.
[[noreturn]] void refuse_name(std::string message, const std::string& key,
                              const std::vector<std::string>& known, const std::string& list_label);

}  // namespace stepwise
