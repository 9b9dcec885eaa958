// `stepwise solve --problem P --method M [--dt DT | --rtol R --atol A] [--until T]
//  [--output-every N | --output-times T1,T2,... | --frame-dt DT] [--out DIR]`:
// one solve, its trajectory, its final state against the reference, and its statistics.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "experiments/output/output_files.hpp"
#include "experiments/output/text_table.hpp"
#include "experiments/request.hpp"
#include "experiments/solve.hpp"
#include "flags.hpp"
#include "integrators/solve_support.hpp"

namespace stepwise {
namespace {

struct SolveArguments {
  std::string problem, method;
  std::vector<std::string> parameters, method_settings;
  std::optional<double> dt, rtol, atol, until, frame_dt;
  std::optional<std::uint64_t> output_every;
  std::string output_times;
  std::uint64_t max_steps = 100'000'000;
  std::string out = "report/out/solve";
};

void run_solve_command(const SolveArguments& args) {
  auto problem = problem_named(args.problem, args.parameters);
  const MethodRequest request{method_name(args.method),
                              args.dt,
                              args.rtol,
                              args.atol,
                              setting_assignments(args.method_settings),
                              args.max_steps};
  // Check the request before the output folder exists
  resolve_request(request, *problem, 0.0,
                  require_positive("until", args.until.value_or(problem->default_end_time())));
  const double T = args.until.value_or(problem->default_end_time());
  std::vector<double> times;
  if (args.frame_dt) times = frame_times(T, *args.frame_dt);
  for (const std::string& item : split_list(args.output_times)) {
    const std::optional<double> t = parse_number(item);
    if (!t) throw UsageError("--output-times: '" + item + "' is not a number");
    times.push_back(*t);
  }
  if (!args.output_times.empty() && times.empty())
    throw UsageError("--output-times needs times, comma-separated");
  OutputFolder folder(args.out);
  const SolveOutcome outcome =
      solve_into(folder, *problem, request, args.until, args.output_every.value_or(0), times);
  folder.commit();

  std::cout << "solve " << outcome.problem << " with " << outcome.method->info.name
            << " to T = " << outcome.T << "\n\n";
  TextTable table({"component", "value", "reference", "abs error"});
  for (std::size_t i = 0; i < outcome.y.size(); ++i) {
    const double r = outcome.reference ? outcome.reference->y[i] : std::nan("");
    table.add({outcome.component_names[i], format_number(outcome.y[i], 16), format_number(r, 16),
               format_number(std::abs(outcome.y[i] - r), 3)});
  }
  table.print(std::cout);
  std::cout << "\n";
  TextTable statistics({"statistic", "value"});
  for (const auto& [key, value] : statistics_rows(outcome.result)) statistics.add({key, value});
  if (outcome.reference) {
    statistics.add({"max abs error", format_number(outcome.max_error, 3) + " (against the " +
                                         outcome.reference->source + ")"});
    const bool all = outcome.digits_components == outcome.y.size();
    statistics.add({"significant correct digits",
                    format_number(outcome.significant_digits, 3) +
                        (all ? ""
                             : " (over the first " + std::to_string(outcome.digits_components) +
                                   " components, as the problem's source takes them)")});
    if (outcome.reference->error > 0.0)
      statistics.add({"reference's own error", format_number(outcome.reference->error, 3)});
  } else {
    statistics.add({"error", "no reference at this T"});
  }
  for (const InvariantDrift& d : outcome.invariants)
    statistics.add({"invariant " + d.name, format_number(d.initial, 10) + " -> " +
                                               format_number(d.final, 10) + ", largest drift " +
                                               format_number(d.largest, 3)});
  statistics.print(std::cout);
  if (!outcome.result.message.empty()) std::cout << "\n" << outcome.result.message << "\n";
  for (const std::string& warning : outcome.warnings)
    std::cerr << "stepwise: warning: " << UsageError::spelled(warning, flag_of) << "\n";
  std::cout << "\nwrote " << folder.final_path("trajectory.csv").string() << ", "
            << (outcome.invariants.empty() ? std::string()
                                           : folder.final_path("invariants.csv").string() + ", ")
            << folder.final_path("final_state.csv").string() << ", "
            << folder.final_path("summary.json").string() << "\n";
  // A solver failure is the one outcome that is not a result
  if (outcome.result.status == SolveStatus::failed)
    throw std::runtime_error(outcome.result.message);
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArguments>();
  CLI::App* command = app.add_subcommand("solve", "Solve one reference problem with one method");
  command->add_option("--problem", args->problem, "Reference problem (see 'stepwise problems')")
      ->required();
  command->add_option("--param", args->parameters, "Problem parameter NAME=VALUE (repeatable)");
  command->add_option("--method", args->method, "Method (see 'stepwise methods')")->required();
  command->add_option("--dt", args->dt, "Step of a fixed-step method");
  command->add_option("--rtol", args->rtol, "Relative tolerance of an adaptive method");
  command->add_option("--atol", args->atol, "Absolute tolerance of an adaptive method");
  command->add_option("--setting", args->method_settings,
                      "Method setting KEY=VALUE, e.g. linear_solver=klu (repeatable)");
  command->add_option("--max-steps", args->max_steps, "Give up after this many steps")
      ->capture_default_str()
      ->check(whole_number_at_least_one);
  command->add_option("--until", args->until, "End time T (default: the problem's)");
  CLI::Option* every = command
                           ->add_option("--output-every", args->output_every,
                                        "trajectory.csv: a row every N steps (default every step, "
                                        "a fixed-step run thinned to about 100 MB)")
                           ->check(whole_number_at_least_one);
  CLI::Option* times = command->add_option("--output-times", args->output_times,
                                           "trajectory.csv: rows at exactly these times, "
                                           "comma-separated (the method lands there)");
  command
      ->add_option("--frame-dt", args->frame_dt,
                   "trajectory.csv: a row every DT (from 0, and at T), landing there")
      ->excludes(every)
      ->excludes(times);
  every->excludes(times);
  command->add_option("--out", args->out, "Output folder")->capture_default_str();
  command->callback([args] { run_solve_command(*args); });
}

}  // namespace stepwise
