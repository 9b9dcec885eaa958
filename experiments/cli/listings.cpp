// `stepwise methods` and `stepwise problems`: what can be chosen by name.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "experiments/data_paths.hpp"
#include "experiments/method_file.hpp"
#include "experiments/output/text_table.hpp"
#include "experiments/request.hpp"
#include "integrators/registry.hpp"
#include "systems/problem_registry.hpp"

namespace stepwise {

void add_methods_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("methods", "List every integrator by name");
  auto verbose = std::make_shared<bool>(false);
  command->add_flag("--notes", *verbose,
                    "Also print what one step means for each method and the settings it takes");
  command->callback([verbose] {
    TextTable table({"name", "family", "order", "kind", "step", "needs", "evals/step", "source"});
    for (const MethodEntry& entry : method_registry()) {
      const MethodInfo& m = entry.info;
      std::string needs = m.needs_jacobian ? "Jacobian" : "-";
      if (m.needs_second_order) needs = "y = [x; v]";
      // fixed, adaptive, or fixed|adaptive (GSL, ARKODE): the step it takes
      const char* step = to_string(m.step_control);
      table.add({m.name, m.family, m.order ? std::to_string(m.order) : "variable",
                 m.implicit ? "implicit" : "explicit", step, needs,
                 m.evaluations_per_step ? std::to_string(m.evaluations_per_step) : "varies",
                 m.source});
    }
    table.print(std::cout);
    std::cout << "\nand method files: a .toml file of your own, or table:NAME from the shelf:";
    for (const std::string& name : shelf_method_names()) std::cout << " " << name;
    std::cout << "\n(see 'stepwise describe METHOD' for any method's theory)\n";
    if (*verbose) {
      std::cout << "\n";
      for (const MethodEntry& entry : method_registry()) {
        std::cout << entry.info.name << ": " << entry.info.description;
        if (!entry.info.step_note.empty()) std::cout << "; " << entry.info.step_note;
        if (!entry.info.settings.empty()) {
          std::cout << " [--setting:";
          for (const std::string& name : entry.info.settings) std::cout << " " << name;
          std::cout << "]";
        }
        std::cout << "\n";
      }
    }
  });
}

void add_problems_command(CLI::App& app) {
  CLI::App* command =
      app.add_subcommand("problems", "List the reference problems and their parameters");
  command->callback([] {
    // The built-in problems, then the shipped ODE files as ode:NAME
    std::vector<std::pair<std::string, std::unique_ptr<ReferenceProblem>>> problems;
    for (const std::string& name : problem_names()) problems.emplace_back(name, make_problem(name));
    for (const std::string& name : shipped_ode_names()) {
      std::vector<std::string> notes;
      problems.emplace_back("ode:" + name, problem_by_name("ode:" + name, {}, &notes));
    }
    TextTable table({"problem", "n", "T", "solution", "parameters (set with --param NAME=VALUE)"});
    for (const auto& [name, problem] : problems) {
      std::string parameters;
      for (const ProblemParameter& p : problem->parameters()) {
        if (!parameters.empty()) parameters += ", ";
        parameters += p.name + "=" + format_number(*p.value, 6);
        if (!p.unit.empty()) parameters += " " + p.unit;
      }
      const char* solution = problem->has_exact_solution() ? "exact"
                             : problem->reference_at_end() ? "reference at T"
                                                           : "reference solve";
      table.add({name, std::to_string(problem->dimension()),
                 format_number(problem->default_end_time(), 6), solution, parameters});
    }
    table.print(std::cout);
    std::cout << "\n";
    for (const auto& [name, problem] : problems)
      std::cout << name << ": " << problem->description() << "\n";
    std::cout << "\nYour own ODE: --problem FILE.toml (see " << ode_directory().string()
              << " for examples)\n";
  });
}

}  // namespace stepwise
