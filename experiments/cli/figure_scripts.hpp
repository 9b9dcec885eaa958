#pragma once
// Running the figure scripts of report/ (Python with matplotlib) from the
// command line: no shell, interrupts passed on, the child ending with us.

#include <string>
#include <vector>

namespace stepwise {

// Runs a program with arguments (no shell); its exit status, or -1.  SIGINT
// and SIGTERM reach it through our handler (interrupts.hpp).
int run_program(const std::vector<std::string>& arguments);

// The interpreter CMake found, if it has matplotlib; "" otherwise.
std::string python_with_matplotlib();

// Runs report/SCRIPT with `arguments` by that interpreter: its exit status.
// Without one, says on stdout how to install it and run SCRIPT by hand, and
// returns -1.
int run_figure_script(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace stepwise
