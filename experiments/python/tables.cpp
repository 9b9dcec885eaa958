#include "tables.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/request.hpp"
#include "experiments/scene_case.hpp"
#include "python_errors.hpp"
#include "systems/particles/scene_reader.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace stepwise::python {
namespace {

// A folder of our own (mkdtemp: mode 0700, a fresh name), removed at the end
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "stepwise-python-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot make a temporary folder in " +
                               fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  fs::path out() const { return path_ / "out"; }

 private:
  fs::path path_;
};

// Runs `write` into a scratch output folder: every file it committed, as text
template <class Write>
py::dict tables_of(Write write) {
  ScratchFolder scratch;
  {
    LongCall call;
    OutputFolder folder(scratch.out());
    write(folder);
    folder.commit();
  }
  py::dict files;
  for (const auto& entry : fs::directory_iterator(scratch.out())) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    files[py::str(entry.path().filename().string())] = text.str();
  }
  return files;
}

void canonical_methods(std::vector<std::string>& methods) {
  for (std::string& m : methods) m = method_by_name(m).info.name;
}

}  // namespace

py::dict convergence_tables(const std::string& problem, const std::string& scene,
                            std::optional<double> until,
                            const std::map<std::string, double>& params,
                            const ConvergenceSettings& given) {
  ConvergenceSettings settings = given;
  canonical_methods(settings.methods);
  if (until) require_positive("until", *until);
  return tables_of([&](OutputFolder& folder) {
    std::unique_ptr<ReferenceProblem> subject;
    std::optional<SceneCase> scene_case;
    ConvergenceCase c;
    if (!scene.empty()) {
      scene_case = load_scene_case(scene, until);
      c = convergence_case(*scene_case);
    } else {
      subject = problem_by_name(problem, params);
      c = convergence_case(*subject, until);
    }
    write_convergence(run_convergence(c, settings), settings, folder);
  });
}

py::dict work_precision_tables(const std::string& problem, const std::string& scene,
                               const std::map<std::string, double>& params,
                               const WorkPrecisionSettings& given) {
  WorkPrecisionSettings settings = given;
  settings.quiet = true;
  canonical_methods(settings.methods);
  require_positive("min_seconds", settings.min_seconds);
  return tables_of([&](OutputFolder& folder) {
    WorkPrecisionResult result;
    if (!scene.empty()) {
      const SceneCase s = load_scene_case(scene, settings.until);
      result = run_work_precision(*s.system, s.name, s.y0, s.T, s.reference, settings);
    } else {
      const auto subject = problem_by_name(problem, params);
      result = run_work_precision(*subject, settings);
    }
    write_work_precision(result, settings, folder);
  });
}

py::dict stability_tables(const StabilitySettings& given) {
  StabilitySettings settings = given;
  canonical_methods(settings.methods);
  return tables_of(
      [&](OutputFolder& folder) { write_stability(run_stability(settings), settings, folder); });
}

py::dict problem_stability_tables(const std::string& problem,
                                  const std::map<std::string, double>& params,
                                  const ProblemStabilitySettings& given) {
  ProblemStabilitySettings settings = given;
  canonical_methods(settings.methods);
  const auto subject = problem_by_name(problem, params);
  return tables_of([&](OutputFolder& folder) {
    write_problem_stability(run_problem_stability(*subject, settings), settings, folder);
  });
}

py::dict step_limit_tables(const std::string& scene, std::optional<double> until,
                           const std::vector<std::string>& methods) {
  StepLimitSettings settings{methods, 1.0};
  canonical_methods(settings.methods);
  const particles::Scene description = particles::read_scene_file(scene);
  settings.until = until.value_or(description.simulation.until.value_or(1.0));
  const auto system = particles::make_particle_system(description);
  std::vector<double> y0(system->dimension());
  system->initial_state(y0);
  return tables_of([&](OutputFolder& folder) {
    write_step_limit(run_step_limit(*system, y0, scene, settings), settings, folder);
  });
}

}  // namespace stepwise::python
