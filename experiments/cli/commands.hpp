#pragma once
// The subcommands of the `stepwise` program; each add_*_command is defined in
// the file of its experiment and registered in main.cpp.

namespace CLI {
class App;
}

namespace stepwise {

void add_methods_command(CLI::App& app);         // listings.cpp
void add_problems_command(CLI::App& app);        // listings.cpp
void add_convergence_command(CLI::App& app);     // convergence_command.cpp
void add_stability_command(CLI::App& app);       // stability_command.cpp
void add_simulate_command(CLI::App& app);        // simulate_command.cpp
void add_report_command(CLI::App& app);          // report_command.cpp
void add_step_limit_command(CLI::App& app);      // step_limit_command.cpp
void add_solve_command(CLI::App& app);           // solve_command.cpp
void add_work_precision_command(CLI::App& app);  // work_precision_command.cpp
void add_describe_command(CLI::App& app);        // describe_command.cpp
void add_plot_command(CLI::App& app);            // plot_command.cpp

}  // namespace stepwise
