// `stepwise work-precision --problem P --method M1,M2,... [--out DIR]`
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "experiments/output/text_table.hpp"
#include "experiments/request.hpp"
#include "experiments/scene_case.hpp"
#include "experiments/work_precision.hpp"
#include "flags.hpp"

namespace stepwise {
namespace {

struct WorkPrecisionArguments {
  SubjectFlags subject;
  std::string methods;
  std::vector<std::string> method_settings;
  WorkPrecisionSettings settings;
  std::string out = "report/out/work_precision";
};

void print_table(const WorkPrecisionResult& result) {
  std::cout << "Work-precision on " << result.problem << " to T = " << result.T
            << " (max-norm error against the " << result.reference_source;
  if (result.reference_error > 0.0)
    std::cout << ", whose own error is " << format_number(result.reference_error, 3);
  std::cout << "; wall time: median of repeated solves)\n\n";
  TextTable table(
      {"method", "setting", "error", "rhs evals", "jac evals", "steps", "wall s", "status"});
  for (const WorkPrecisionPoint& p : result.points)
    table.add({p.method, p.setting_name + " " + format_number(p.setting, 3),
               format_number(p.error, 3), std::to_string(p.rhs_evals),
               std::to_string(p.jacobian_evals), std::to_string(p.steps),
               format_number(p.wall_seconds, 3), p.status});
  table.print(std::cout);
  std::cout << "\n";
  TextTable summary(
      {"method", "error at cheapest", "error at most expensive", "falls by", "best error"});
  for (const MethodSummary& s : summarize(result))
    summary.add({s.method, format_number(s.cheapest.error, 3),
                 format_number(s.most_expensive.error, 3),
                 format_number(s.cheapest.error / s.most_expensive.error, 3),
                 format_number(s.best_error, 3)});
  summary.print(std::cout);
}

}  // namespace

void add_work_precision_command(CLI::App& app) {
  auto args = std::make_shared<WorkPrecisionArguments>();
  WorkPrecisionSettings& s = args->settings;
  CLI::App* command = app.add_subcommand(
      "work-precision",
      "Error against cost (evaluations, wall time) over a sweep of dt or tolerance");
  add_subject_options(*command, args->subject);
  command->add_option("--method", args->methods, "Methods, comma-separated")->required();
  command->add_option("--setting", args->method_settings,
                      "Method setting KEY=VALUE, e.g. linear_solver=klu, for each method that "
                      "takes it (repeatable)");
  command->add_option("--until", s.until, "End time T (default: the problem's)");
  command->add_option("--tol-max", s.tol_max, "Loosest rtol = atol")->capture_default_str();
  command->add_option("--tol-min", s.tol_min, "Tightest rtol = atol")->capture_default_str();
  command->add_option("--per-decade", s.per_decade, "Tolerances per factor 10")
      ->capture_default_str();
  command->add_option("--dt-max", s.dt_max, "Largest fixed step (default T/8)");
  command->add_option("--dt-min", s.dt_min, "Smallest fixed step (default T/8192)");
  command->add_option("--points", s.points, "Number of fixed steps (geometric)")
      ->capture_default_str();
  command
      ->add_option("--min-seconds", s.min_seconds,
                   "Repeat each solve until the repeats add up to this (s)")
      ->capture_default_str();
  command->add_option("--out", args->out, "Output folder")->capture_default_str();
  command->add_flag("--quiet", s.quiet, "No progress on stderr");
  command->callback([args] {
    require_one_subject(args->subject);
    WorkPrecisionSettings settings = args->settings;
    settings.methods = method_list(args->methods);
    settings.method_settings = setting_assignments(args->method_settings);
    require_positive("min_seconds", settings.min_seconds);
    for (const std::string& m : settings.methods) method_by_name(m);  // unknown names first
    OutputFolder folder(args->out);
    WorkPrecisionResult result;
    if (!args->subject.scene.empty()) {
      const SceneCase scene = load_scene_case(args->subject.scene, settings.until);
      std::cout << "reference: " << scene.reference.source << "; reference error "
                << format_number(scene.reference.error, 3) << "\n";
      result = run_work_precision(*scene.system, scene.name, scene.y0, scene.T, scene.reference,
                                  settings);
    } else {
      auto problem = problem_named(args->subject.problem, args->subject.parameters);
      result = run_work_precision(*problem, settings);
    }
    write_work_precision(result, settings, folder);
    folder.commit();
    print_table(result);
    std::cout << "\nwrote " << folder.final_path("work_precision.csv").string() << "\n";
  });
}

}  // namespace stepwise
