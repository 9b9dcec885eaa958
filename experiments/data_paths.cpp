#include "data_paths.hpp"

#include <cstdlib>
#include <system_error>
#include <vector>

namespace stepwise {
namespace {

namespace fs = std::filesystem;

// The first candidate folder that holds `marker`, else the last candidate
fs::path first_holding(const char* data_subfolder, const fs::path& source, const char* marker) {
  std::vector<fs::path> candidates;
  if (const char* data = std::getenv("STEPWISE_DATA_DIR"); data && *data)
    candidates.push_back(fs::path(data) / data_subfolder);
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error)
    candidates.push_back(program.parent_path().parent_path() / "share/stepwise" / data_subfolder);
  candidates.push_back(fs::path(STEPWISE_INSTALL_DATA_DIR) / data_subfolder);
  candidates.push_back(source);
  for (const fs::path& folder : candidates)
    if (fs::exists(folder / marker, error)) return folder;
  return source;
}

}  // namespace

fs::path report_directory() {
  return first_holding("report", STEPWISE_SOURCE_REPORT_DIR, "make_figures.py");
}

fs::path method_directory() {
  return first_holding("methods", STEPWISE_SOURCE_METHOD_DIR, "ralston.toml");
}

fs::path ode_directory() {
  return first_holding("odes", STEPWISE_SOURCE_ODE_DIR, "lotka-volterra.toml");
}

fs::path scene_directory() {
  return first_holding("scenes", STEPWISE_SOURCE_SCENE_DIR, "pendulum.toml");
}

}  // namespace stepwise
