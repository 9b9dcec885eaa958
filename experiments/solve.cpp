#include "solve.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "output/output_files.hpp"
#include "output/text_table.hpp"
#include "significant_digits.hpp"

namespace stepwise {

SolveOutcome run_solve(const ReferenceProblem& problem, const MethodRequest& request,
                       std::optional<double> until, const SolveOutput& output) {
  SolveOutcome outcome;
  outcome.problem = problem.name();
  outcome.description = problem.description();
  outcome.component_names = problem.component_names();
  outcome.T = require_positive("until", until.value_or(problem.default_end_time()));
  CheckedRequest run = resolve_request(request, problem, 0.0, outcome.T);
  run.options.output_every = output.every;
  run.options.output_times = output.times;
  outcome.method = run.method;
  outcome.y.resize(problem.dimension());
  problem.initial_state(outcome.y);
  const std::vector<double> y0 = outcome.y;

  // Each invariant at the start, then its drift at every state shown
  std::vector<double> values(problem.invariant_names().size());
  problem.invariants(0.0, y0, values);
  for (std::size_t i = 0; i < values.size(); ++i)
    outcome.invariants.push_back({problem.invariant_names()[i], values[i], values[i], 0.0});
  const auto track = [&](double t, std::span<const double> y) {
    problem.invariants(t, y, values);
    for (std::size_t i = 0; i < values.size(); ++i) {
      InvariantDrift& d = outcome.invariants[i];
      d.final = values[i];
      d.largest = std::max(d.largest, std::abs(values[i] - d.initial));
    }
  };
  Observer observe;
  if (output.observe || !values.empty())
    observe = [&](double t, std::span<const double> y) {
      track(t, y);
      if (output.observe) output.observe(t, y);
    };
  outcome.result =
      run.method->make()->integrate(problem, 0.0, outcome.T, outcome.y, run.options, observe);
  // The final state too, which output times ending before T do not show
  if (outcome.result.status == SolveStatus::ok) track(outcome.T, outcome.y);

  outcome.reference = known_reference(problem, outcome.T);
  if (!outcome.reference && outcome.result.status == SolveStatus::ok) {
    try {
      outcome.reference = solved_reference(problem, y0, outcome.T);
    } catch (const std::runtime_error& e) {  // the solution the method found has none to meet
      outcome.warnings.push_back(std::string("no reference: ") + e.what());
    }
  }
  outcome.significant_digits = std::numeric_limits<double>::quiet_NaN();
  outcome.digits_components = problem.digits_components();
  if (outcome.reference) {
    for (std::size_t i = 0; i < outcome.y.size(); ++i)
      outcome.max_error =
          std::max(outcome.max_error, std::abs(outcome.y[i] - outcome.reference->y[i]));
    const std::size_t k = outcome.digits_components;
    outcome.significant_digits =
        significant_correct_digits(std::span<const double>(outcome.y).first(k),
                                   std::span<const double>(outcome.reference->y).first(k));
    if (outcome.reference->error > 0.0 && outcome.max_error < 10.0 * outcome.reference->error)
      outcome.warnings.push_back("the error " + format_number(outcome.max_error, 3) +
                                 " is below ten times the reference solve's own error " +
                                 format_number(outcome.reference->error, 3) +
                                 ": it is not measured");
  }
  if (const std::string violation = problem.domain_violation(outcome.y); !violation.empty())
    outcome.warnings.push_back("the final state leaves the problem's domain: " + violation +
                               " (the tolerances let the solution drift there; try tighter ones)");
  for (const InvariantDrift& d : outcome.invariants)
    if (d.largest > 1e-3 * std::max(1.0, std::abs(d.initial)))
      outcome.warnings.push_back("the invariant " + d.name + " drifted from " +
                                 format_number(d.initial, 6) + " by up to " +
                                 format_number(d.largest, 3) +
                                 ": the exact solution keeps it, this method does not");
  return outcome;
}

namespace {

// trajectory.csv beyond this is thinned (fixed steps) or warned about
constexpr double large_trajectory_bytes = 100e6;

// Shortest round-trip text of x, after a comma
void append(std::string& line, double x) {
  char buffer[32];
  line += ',';
  line.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}

void write_header(std::ostream& out, const std::vector<std::string>& names) {
  out << 't';
  for (const std::string& name : names) out << ',' << name;
  out << '\n';
}

}  // namespace

SolveOutcome solve_into(OutputFolder& folder, const ReferenceProblem& problem,
                        const MethodRequest& request, std::optional<double> until,
                        std::uint64_t every, const std::vector<double>& times) {
  const double T = require_positive("until", until.value_or(problem.default_end_time()));
  const CheckedRequest run = resolve_request(request, problem, 0.0, T);
  const double row_bytes = 20.0 * double(problem.dimension() + 1);
  std::vector<std::string> notes;
  if (every == 0) {
    every = 1;
    if (run.options.dt && times.empty()) {
      const double bytes = (std::ceil(T / *run.options.dt) + 1.0) * row_bytes;
      if (bytes > large_trajectory_bytes) {
        every = std::uint64_t(std::ceil(bytes / large_trajectory_bytes));
        notes.push_back("trajectory.csv holds every " + std::to_string(every) +
                        "th step, to stay near 100 MB ({output_every} 1 writes all)");
      }
    }
  }
  SolveOutput output{every, times, {}};
  std::ostream& trajectory = folder.open("trajectory.csv");
  write_header(trajectory, problem.component_names());
  std::ostream* invariants = nullptr;
  if (!problem.invariant_names().empty()) {
    invariants = &folder.open("invariants.csv");
    write_header(*invariants, problem.invariant_names());
  }
  std::vector<double> values(problem.invariant_names().size());
  std::string line;
  double written = 0.0;
  output.observe = [&](double t, std::span<const double> y) {
    line.clear();
    append(line, t);
    for (const double v : y) append(line, v);
    trajectory.write(line.data() + 1, std::streamsize(line.size() - 1)) << '\n';
    written += double(line.size());
    if (!invariants) return;
    problem.invariants(t, y, values);
    line.clear();
    append(line, t);
    for (const double v : values) append(line, v);
    invariants->write(line.data() + 1, std::streamsize(line.size() - 1)) << '\n';
  };
  SolveOutcome outcome = run_solve(problem, request, until, output);
  if (written > large_trajectory_bytes)
    outcome.warnings.push_back(
        "trajectory.csv is " + format_number(written / 1e6, 3) + " MB: {output_every} " +
        std::to_string(std::uint64_t(std::ceil(written / large_trajectory_bytes * double(every)))) +
        " keeps it near 100 MB");
  outcome.warnings.insert(outcome.warnings.begin(), notes.begin(), notes.end());
  write_solve(outcome, request, folder);
  return outcome;
}

std::vector<std::pair<std::string, std::string>> statistics_rows(const SolveResult& r) {
  const SolveStatistics& s = r.statistics;
  return {{"status", to_string(r.status)},
          {"t_reached", format_number(r.t_reached, 17)},
          {"steps", std::to_string(s.steps)},
          {"rejected_steps", std::to_string(s.rejected_steps)},
          {"rhs_evals", std::to_string(s.rhs_evals)},
          {"jacobian_evals", std::to_string(s.jacobian_evals)},
          {"jacobian_source", s.jacobian_source},
          {"linear_solver_setups", std::to_string(s.linear_solver_setups)},
          {"linear_solves", std::to_string(s.linear_solves)},
          {"newton_iterations", std::to_string(s.newton_iterations)},
          {"newton_failures", std::to_string(s.newton_failures)},
          {"error_test_failures", std::to_string(s.error_test_failures)},
          {"split_steps", std::to_string(s.split_steps)},
          {"last_order", std::to_string(s.last_order)},
          {"last_step", format_number(s.last_step, 6)},
          {"wall_seconds", format_number(s.wall_seconds, 4)}};
}

void write_solve(const SolveOutcome& outcome, const MethodRequest& request, OutputFolder& folder) {
  std::ostream& csv = folder.open("final_state.csv");
  csv << "component,name,value,reference,abs_error\n";
  for (std::size_t i = 0; i < outcome.y.size(); ++i) {
    const double r = outcome.reference ? outcome.reference->y[i] : std::nan("");
    csv << i << ',' << outcome.component_names[i] << ',' << outcome.y[i] << ',' << r << ','
        << std::abs(outcome.y[i] - r) << '\n';
  }
  Provenance summary{"summary", command_line(), {}, {}};
  summary.parameters = {{"problem", outcome.problem},
                        {"description", outcome.description},
                        {"components",
                         [&] {
                           std::string names;
                           for (const std::string& n : outcome.component_names)
                             names += (names.empty() ? "" : ",") + n;
                           return names;
                         }()},
                        {"method", outcome.method->info.name},
                        {"T", format_number(outcome.T, 17)}};
  if (request.dt) summary.parameters["dt"] = format_number(*request.dt, 17);
  if (request.rtol) summary.parameters["rtol"] = format_number(*request.rtol, 17);
  if (request.atol) summary.parameters["atol"] = format_number(*request.atol, 17);
  for (const auto& [key, value] : request.settings) summary.parameters["setting " + key] = value;
  for (const auto& [key, value] : statistics_rows(outcome.result)) summary.results[key] = value;
  if (!outcome.result.message.empty()) summary.results["message"] = outcome.result.message;
  if (outcome.reference) {
    summary.results["reference"] = outcome.reference->source;
    summary.results["max_abs_error"] = format_number(outcome.max_error, 6);
    summary.results["significant_correct_digits"] = format_number(outcome.significant_digits, 4);
    summary.results["significant_correct_digits_over"] =
        outcome.digits_components == outcome.y.size()
            ? "every component"
            : "the first " + std::to_string(outcome.digits_components) +
                  " components, as the problem's source takes them";
  }
  for (const InvariantDrift& d : outcome.invariants) {
    summary.results["invariant " + d.name + " initial"] = format_number(d.initial, 17);
    summary.results["invariant " + d.name + " final"] = format_number(d.final, 17);
    summary.results["invariant " + d.name + " largest drift"] = format_number(d.largest, 6);
  }
  if (outcome.reference && outcome.reference->error > 0.0)
    summary.results["reference_error"] = format_number(outcome.reference->error, 3);
  for (std::size_t i = 0; i < outcome.warnings.size(); ++i)
    summary.results["warning " + std::to_string(i + 1)] = outcome.warnings[i];
  write_provenance(folder, summary);
}

}  // namespace stepwise
