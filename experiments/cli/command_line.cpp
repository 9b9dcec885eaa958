#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <new>

#include "commands.hpp"
#include "experiments/output/interrupts.hpp"
#include "experiments/output/output_files.hpp"
#include "experiments/request.hpp"
#include "flags.hpp"
#include "integrators/integrator.hpp"
#include "systems/nearest_name.hpp"

namespace stepwise {

int run_command_line(int argc, char** argv) {
  set_command_line(argc, argv);
  CLI::App app{"stepwise: compare and teach ODE integrators on particle systems"};
  app.require_subcommand(1);
  add_methods_command(app);
  add_problems_command(app);
  add_convergence_command(app);
  add_stability_command(app);
  add_step_limit_command(app);
  add_simulate_command(app);
  add_report_command(app);
  add_solve_command(app);
  add_work_precision_command(app);
  add_describe_command(app);
  add_plot_command(app);
  // Numbers as typed: decimal only, for every option of every subcommand
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* option : command->get_options()) {
      const std::string type = option->get_type_name();
      if (type == "FLOAT")
        option->check(decimal_number);
      else if (type == "INT" || type == "UINT")
        option->check(decimal_integer);
    }

  // An unknown command is named, with the nearest known one
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
      names.push_back(command->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = nearest_name(argv[1], names);
      std::cerr << "stepwise: unknown command '" << argv[1] << "'"
                << (near.empty() ? "" : " (did you mean '" + near + "'?)")
                << "\n(see 'stepwise --help' for the commands)\n";
      return exit_usage;
    }
  }

  install_interrupt_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "stepwise: " << e.what() << "\n(see 'stepwise --help')\n";
    return exit_usage;
  } catch (const UsageError& e) {  // the library's parameters spelled as flags
    std::cerr << "stepwise: " << e.spelled_with(flag_of) << "\n";
    return exit_usage;
  } catch (const std::invalid_argument& e) {  // SceneError, MissingCapability
    std::cerr << "stepwise: " << e.what() << "\n";
    return exit_usage;
  } catch (const OutputError& e) {
    std::cerr << "stepwise: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::bad_alloc&) {  // a scene or run too large for this machine
    std::cerr << "stepwise: out of memory: the scene or the run asked for more memory than is "
                 "available; make it smaller (no output was written)\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "stepwise: error: " << e.what() << "\n";
    return exit_failure;
  }
  return exit_ok;
}

}  // namespace stepwise
