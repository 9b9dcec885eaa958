// `stepwise convergence --problem P --method M1,M2 ...`
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "experiments/convergence.hpp"
#include "experiments/output/text_table.hpp"
#include "experiments/request.hpp"
#include "experiments/scene_case.hpp"
#include "flags.hpp"

namespace stepwise {
namespace {

struct ConvergenceArguments {
  SubjectFlags subject;
  std::string methods;
  std::optional<double> until, dt_max, dt_min;
  int points = 9;
  double tol_max = 1e-3, tol_min = 1e-11;
  int per_decade = 1;
  std::string out = "report/out/convergence";
};

void print_orders(const ConvergenceResult& result) {
  std::cout << "Convergence on " << result.case_name << " to T = " << result.T
            << " (max-norm errors; orders fitted on log(error) against log(dt); with step-size "
               "control, against log(T/steps) over the tolerances)\n\n";
  TextTable table({"method", "expected", "theory", "global order", "local order", "adaptive order",
                   "tol exponent", "residual", "fitted dt", "note"});
  const auto order = [](bool ran, double slope) { return ran ? format_number(slope, 3) : "-"; };
  for (const MethodOrders& o : result.orders) {
    const std::string range = o.global.points_used
                                  ? format_number(o.global.dt_smallest, 3) + " .. " +
                                        format_number(o.global.dt_largest, 3)
                                  : "-";
    table.add({o.method, o.expected_order ? std::to_string(o.expected_order) : "varies",
               o.theory_order >= 0 ? std::to_string(o.theory_order) : "-",
               order(o.fixed_step, o.global.slope), order(o.fixed_step, o.local.slope),
               order(o.adaptive, o.adaptive_order.slope), order(o.adaptive, o.tolerance_exponent),
               o.fixed_step ? format_number(o.global.residual, 2) : "-", range,
               UsageError::spelled(orders_note(o), flag_of)});
  }
  table.print(std::cout);
}

}  // namespace

void add_convergence_command(CLI::App& app) {
  auto args = std::make_shared<ConvergenceArguments>();
  CLI::App* command =
      app.add_subcommand("convergence", "Global and local error against dt, and the fitted orders");
  add_subject_options(*command, args->subject);
  command->add_option("--method", args->methods, "Methods, comma-separated")->required();
  command->add_option("--until", args->until, "End time T (default: the problem's)");
  command->add_option("--dt-max", args->dt_max, "Largest step (default T/16)");
  command->add_option("--dt-min", args->dt_min, "Smallest step (default T/4096)");
  command->add_option("--points", args->points, "Number of step sizes (geometric)")
      ->capture_default_str();
  command
      ->add_option("--tol-max", args->tol_max,
                   "Methods with step-size control: loosest rtol = atol")
      ->capture_default_str();
  command->add_option("--tol-min", args->tol_min, "... tightest rtol = atol")
      ->capture_default_str();
  command->add_option("--per-decade", args->per_decade, "... tolerances per factor 10")
      ->capture_default_str();
  command->add_option("--out", args->out, "Output folder")->capture_default_str();
  command->callback([args] {
    require_one_subject(args->subject);
    if (args->until) require_positive("until", *args->until);
    std::unique_ptr<ReferenceProblem> problem;
    std::optional<SceneCase> scene;
    ConvergenceCase c;
    if (!args->subject.scene.empty()) {
      scene = load_scene_case(args->subject.scene, args->until);
      std::cout << "reference: " << scene->reference.source << "; reference error "
                << format_number(scene->reference.error, 3)
                << " (errors below 10x it not fitted)\n";
      c = convergence_case(*scene);
    } else {
      problem = problem_named(args->subject.problem, args->subject.parameters);
      c = convergence_case(*problem, args->until);
    }
    const ConvergenceSettings settings{method_list(args->methods),
                                       args->dt_max,
                                       args->dt_min,
                                       args->points,
                                       args->tol_max,
                                       args->tol_min,
                                       args->per_decade};
    OutputFolder folder(args->out);
    const ConvergenceResult result = run_convergence(c, settings);
    if (!scene && result.reference_error > 0.0)
      std::cout << "reference: a CVODE BDF solve at rtol 1e-12, checked by dopri5; reference error "
                << format_number(result.reference_error, 3) << " (errors below 10x it not fitted)\n";
    write_convergence(result, settings, folder);
    folder.commit();
    print_orders(result);
    std::cout << "\nwrote " << folder.final_path("convergence.csv").string() << ", "
              << folder.final_path("orders.csv").string() << "\n";
  });
}

}  // namespace stepwise
