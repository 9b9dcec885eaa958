// `stepwise simulate SCENE [--method M] [--dt DT | --rtol R --atol A] [--until T]
//  [--output-every N] [--threads N] [--out DIR]`
#include <CLI/CLI.hpp>
#include <iostream>
#include <stdexcept>

#include "commands.hpp"
#include "experiments/request.hpp"
#include "experiments/simulate.hpp"
#include "flags.hpp"

namespace stepwise {

void add_simulate_command(CLI::App& app) {
  auto request = std::make_shared<SimulateRequest>();
  auto settings = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Simulate a particle scene: trajectory.csv, energy.csv, summary.json, player.html");
  command->add_option("scene", request->scene, "Scene file (TOML; see README 'Scene files')")
      ->required();
  command->add_option("--method", request->method, "Method (see 'stepwise methods'; default rk4)");
  command->add_option("--dt", request->dt, "Step size of a fixed-step method (s)");
  command->add_option("--rtol", request->rtol, "Relative tolerance of an adaptive method");
  command->add_option("--atol", request->atol, "Absolute tolerance of an adaptive method");
  command->add_option("--until", request->until, "End time (s)");
  CLI::Option* every =
      command->add_option("--output-every", request->output_every, "Write a frame every N steps")
          ->check(whole_number_at_least_one);
  command
      ->add_option("--frame-dt", request->frame_dt,
                   "Write a frame every DT seconds (the method lands there)")
      ->excludes(every);
  command->add_option("--setting", *settings,
                      "Method setting KEY=VALUE, repeatable (linear_solver=klu for CVODE)");
  command->add_option("--out", request->out, "Output folder")->capture_default_str();
  command
      ->add_option("--threads", request->threads,
                   "Threads of the derivative and of the iterative linear solvers' products (0: "
                   "every core; scenes under 2048 free particles use one); the results do not "
                   "depend on it")
      ->capture_default_str();
  command->add_flag("--quiet", request->quiet, "No progress on stderr");
  command->callback([request, settings] {
    request->settings = setting_assignments(*settings);
    if (request->method) request->method = method_name(*request->method);
    request->warn = [](const std::string& warning) {
      std::cerr << "stepwise: warning: " << UsageError::spelled(warning, flag_of) << "\n";
    };
    const SimulateOutcome outcome = run_simulate(*request);
    const SolveResult& r = outcome.result;
    std::cout << "simulate: " << to_string(r.status) << " at t = " << r.t_reached << " after "
              << r.statistics.steps << " steps, " << r.statistics.rhs_evals
              << " derivative evaluations, " << r.statistics.wall_seconds << " s ("
              << outcome.method << "; effects:";
    for (const std::string& e : outcome.effects) std::cout << " " << e;
    if (outcome.effects.empty()) std::cout << " none";
    std::cout << ")\n";
    if (!r.message.empty()) std::cout << "simulate: " << r.message << "\n";
    if (r.statistics.split_steps > 0)
      std::cout
          << "simulate: " << r.statistics.split_steps
          << (r.statistics.split_steps == 1 ? " step failed (Newton) and was"
                                             : " steps failed (Newton) and were")
          << " retried as halves; the frames stay on the dt grid\n";
    std::cout << "wrote " << outcome.frames << (outcome.frames == 1 ? " frame to " : " frames to ")
              << outcome.folder.string() << "\n";
    std::cout << outcome.player << "\n";
    // A solver failure is the one outcome that is not a result
    if (r.status == SolveStatus::failed) throw std::runtime_error(r.message);
  });
}

}  // namespace stepwise
