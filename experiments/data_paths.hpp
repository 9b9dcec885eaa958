#pragma once
// Where stepwise finds what it reads at run time beside its input: the
// figure scripts and page templates (the source tree's report/) and the
// example scenes (experiments/scenes/), the method files (integrators/methods/) and the
// ODE files (systems/odes/).  The first of these that holds them:
//   1. $STEPWISE_DATA_DIR/report, /scenes, /methods and /odes;
//   2. share/stepwise/ beside the running program (<prefix>/bin/../share/stepwise),
//      where `cmake --install` puts them;
//   3. the same under the install prefix configured at build time;
//   4. the source tree it was built from.
// With none, the source tree's paths are returned, and reading them fails with a message that names
// them.

#include <filesystem>

namespace stepwise {

std::filesystem::path report_directory();  // make_figures.py, player.html, ...
std::filesystem::path scene_directory();   // pendulum.toml, cloth.toml, ...
// The shelf of method files: ralston.toml, gauss2.toml, ...
std::filesystem::path method_directory();
// The shipped ODE files: lotka-volterra.toml, pendulum.toml, ...
std::filesystem::path ode_directory();

}  // namespace stepwise
