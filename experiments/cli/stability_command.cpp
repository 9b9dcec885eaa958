// `stepwise stability --method M1,M2 --k K ...`, `... --region`, or
// `... --problem P` (the largest stable step on a problem's linear part).
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "experiments/output/text_table.hpp"
#include "experiments/problem_stability.hpp"
#include "experiments/request.hpp"
#include "experiments/stability.hpp"
#include "experiments/stability_region.hpp"
#include "flags.hpp"

namespace stepwise {

void add_stability_command(CLI::App& app) {
  auto settings = std::make_shared<StabilitySettings>();
  auto methods = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("report/out/stability");
  auto region = std::make_shared<RegionSettings>();
  auto want_region = std::make_shared<bool>(false);
  auto problem = std::make_shared<std::string>();
  auto parameters = std::make_shared<std::vector<std::string>>();
  auto on_problem = std::make_shared<ProblemStabilitySettings>();
  CLI::App* command = app.add_subcommand(
      "stability", "Per-step amplification on x' = -k x and the measured stability threshold");
  command->add_option("--method", *methods, "Fixed-step methods, comma-separated")->required();
  command->add_option("--k", settings->k, "Decay rate k (1/s)")->capture_default_str();
  command->add_option("--kdt-min", settings->kdt_min, "Smallest k dt of the sweep")
      ->capture_default_str();
  command->add_option("--kdt-max", settings->kdt_max, "Largest k dt of the sweep")
      ->capture_default_str();
  command->add_option("--points", settings->points, "Number of k dt values")->capture_default_str();
  command
      ->add_option("--trajectory-kdt", settings->trajectory_kdt,
                   "k dt values whose x_n are written to trajectories.csv")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--out", *out, "Output folder")->capture_default_str();
  CLI::Option* region_flag =
      command->add_flag("--region", *want_region,
                        "Measure the stability region in the complex plane instead (region.csv)");
  command
      ->add_option("--problem", *problem,
                   "Instead: the largest stable step on this problem's linear part (its "
                   "Jacobian's eigenvalues; an ODE file or a built-in problem)")
      ->excludes(region_flag);
  command->add_option("--param", *parameters, "Problem parameter NAME=VALUE (repeatable)");
  command->add_option("--steps", on_problem->steps, "With --problem: steps per measurement")
      ->capture_default_str();
  command->add_option("--re-min", region->re_min, "Region: smallest Re(z)")->capture_default_str();
  command->add_option("--re-max", region->re_max, "Region: largest Re(z)")->capture_default_str();
  command->add_option("--im-min", region->im_min, "Region: smallest Im(z)")->capture_default_str();
  command->add_option("--im-max", region->im_max, "Region: largest Im(z)")->capture_default_str();
  command->add_option("--grid", region->grid, "Region: points per axis")->capture_default_str();
  command->callback([settings, methods, out, region, want_region, problem, parameters, on_problem] {
    if (!problem->empty()) {
      const auto subject = problem_named(*problem, *parameters);
      on_problem->methods = method_list(*methods);
      const ProblemStabilityResult result = run_problem_stability(*subject, *on_problem);
      OutputFolder folder(*out);
      write_problem_stability(result, *on_problem, folder);
      folder.commit();
      std::cout << "Stability on " << result.problem << (result.linear ? "" : " (linearized)")
                << ": the largest stable dt, from the eigenvalues of its Jacobian (spectral "
                   "radius "
                << format_number(result.spectral_radius, 4) << ")\n\n";
      TextTable table(
          {"method", "theory dt (|R(lambda dt)| <= 1)", "measured dt", "measured dt * rho"});
      const auto shown = [](double dt) {
        return dt == 0.0 ? std::string("none (grows at every dt)") : format_number(dt, 5);
      };
      for (const ProblemThreshold& t : result.thresholds)
        table.add({t.method, shown(t.theory_dt), shown(t.measured_dt),
                   format_number(t.measured_dt * result.spectral_radius, 5)});
      table.print(std::cout);
      for (const std::string& warning : result.warnings)
        std::cerr << "stepwise: warning: " << warning << "\n";
      std::cout << "\nwrote " << folder.final_path("problem_thresholds.csv").string() << ", "
                << folder.final_path("eigenvalues.csv").string() << "\n";
      return;
    }
    if (*want_region) {
      region->methods = method_list(*methods);
      OutputFolder folder(*out);
      const std::vector<MethodRegion> regions = run_stability_region(*region);
      write_stability_region(regions, *region, folder);
      folder.commit();
      std::cout << "Stability regions: growth per step of y' = lambda y at z = lambda h on a "
                << region->grid << " x " << region->grid << " grid\n\n";
      TextTable table({"method", "stable points", "max |growth - |R(z)||"});
      for (const MethodRegion& r : regions) {
        std::size_t stable = 0;
        for (const RegionSample& p : r.samples) stable += p.growth <= 1.0 ? 1 : 0;
        table.add({r.method, std::to_string(stable) + " / " + std::to_string(r.samples.size()),
                   format_number(r.largest_deviation, 3)});
      }
      table.print(std::cout);
      std::cout << "\nwrote " << folder.final_path("region.csv").string() << "\n";
      return;
    }
    settings->methods = method_list(*methods);
    OutputFolder folder(*out);
    const StabilityResult result = run_stability(*settings);
    write_stability(result, *settings, folder);
    folder.commit();
    std::cout << "Stability on x' = -k x, k = " << settings->k
              << ": the largest k dt with per-step amplification <= 1\n\n";
    TextTable table({"method", "on", "theory k dt", "measured k dt"});
    for (const StabilityThreshold& t : result.thresholds)
      table.add({t.method, test_equation(t.oscillator), format_number(t.theory_kdt, 5),
                 format_number(t.measured_kdt, 5)});
    table.print(std::cout);
    std::cout << "\nwrote " << folder.final_path("stability.csv").string() << ", "
              << folder.final_path("thresholds.csv").string() << "\n";
  });
}

}  // namespace stepwise
