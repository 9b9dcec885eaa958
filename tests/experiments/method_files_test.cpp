// Methods from files (experiments/method_file.hpp): every mistake located,
// inconsistencies warned, and the shipped shelf's theory checked against
// its sources and against measurement.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/convergence.hpp"
#include "experiments/data_paths.hpp"
#include "experiments/describe.hpp"
#include "experiments/method_file.hpp"
#include "experiments/request.hpp"
#include "experiments/stability.hpp"
#include "experiments/stability_region.hpp"
#include "integrators/tableau/formula_methods.hpp"
#include "integrators/tableau/multistep_theory.hpp"
#include "integrators/tableau/stability_polynomial.hpp"
#include "systems/problem_registry.hpp"

using namespace stepwise;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

int file_number = 0;

// The scratch folder of this program's method files, removed at its end
const fs::path& scratch_folder() {
  static const struct Folder {
    fs::path path =
        fs::temp_directory_path() / ("stepwise-method-files-" + std::to_string(::getpid()));
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } folder;
  return folder.path;
}

// A method file in a scratch folder, its name made unique per file
fs::path method_file(const std::string& text) {
  const fs::path& folder = scratch_folder();
  fs::create_directories(folder);
  std::string file = std::to_string(++file_number);
  file.insert(0, 1, 'm');
  file.append(".toml");
  const fs::path path = folder / file;
  std::ofstream(path) << text;
  return path;
}

std::string unique_name() { return "file-method-" + std::to_string(file_number + 1); }

// The error message of reading it
std::string refusal(const std::string& text) {
  const fs::path path = method_file(text);
  try {
    method_from_file(path.string());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("accepted: " << text);
  return "";
}

std::vector<std::string> warnings_of(const std::string& text) {
  std::vector<std::string> warnings;
  method_from_file(method_file(text).string(), &warnings);
  return warnings;
}

}  // namespace

TEST_CASE("every mistake in a method file is refused with file:line:column",
          "[unit][method-file]") {
  const std::string head = "name = \"X\"\n";
  struct Case {
    std::string body;
    std::string at;  // ":LINE:COLUMN: "
    std::string message;
  };
  const std::vector<Case> cases = {
      {"[runge_kutta]\nA = [[0, 0], [1, 0], [0, 1]]\nb = [\"1/2\", \"1/2\"]\n",
       ":3:5: ", "'A' has 3 rows, but b has 2 weights"},
      {"[runge_kutta]\nA = [[0, 0], [1]]\nb = [\"1/2\", \"1/2\"]\n",
       ":3:14: ", "A must be square, 2 x 2"},
      {"[runge_kutta]\nA = [[0, 0], [1, 0]]\nb = [\"1/2\", \"1/2\"]\nc = [0, 1, 2]\n",
       ":5:5: ", "'c' has 3 entries, b has 2"},
      {"[runge_kutta]\nA = [[0, 0], [\"two thirds\", 0]]\nb = [\"1/2\", \"1/2\"]\n",
       ":3:15: ", "is not a rational"},
      {"[runge_kutta]\nA = [[0, 0], [true, 0]]\nb = [\"1/2\", \"1/2\"]\n",
       ":3:15: ", "must be a number or a string holding a rational"},
      {"[runge_kutta]\nA = [[0, 0], [\"1/0\", 0]]\nb = [\"1/2\", \"1/2\"]\n",
       ":3:15: ", "divides by zero"},
      {"[runge_kutta]\nA = [[0, 0], [1, 0]]\nb = [\"1/2\", \"1/2\"]\nbe = [1, 0]\n",
       ":5:1: ", "unknown key 'be' in [runge_kutta]"},
      {"[multistep]\nalpha = [-1, 0]\nbeta = [1, 0]\n",
       ":3:14: ", "alpha_k, the last entry of 'alpha', must not be 0"},
      {"[multistep]\nalpha = [0, -1, 1]\nbeta = [1, 0]\n",
       ":4:8: ", "'beta' has 2 entries, alpha has 3"},
      {"[multistep]\nalpha = [0, -1, 1]\nbeta = [\"-1/2\", \"3/2\", 0]\nstart = \"rk5\"\n",
       ":5:9: ", "start method: unknown method 'rk5'"},
      {"[multistep]\nalpha = [0, -1, 1]\nbeta = [\"-1/2\", \"3/2\", 0]\nstart = \"dopri5x\"\n",
       ":5:9: ", "unknown method"},
      {"orders = 2\n[runge_kutta]\nA = [[0]]\nb = [1]\n",
       ":2:1: ", "unknown key 'orders' (did you mean 'order'?)"},
      {"[runge_kutta]\nA = [[0]]\nb = [1]\n[multistep]\nalpha = [-1, 1]\nbeta = [0, 1]\n",
       ":1:8: ", "exactly one of [runge_kutta] and [multistep]"},
      {"[runge_kutta]\nA = [[0]]\nb = [1\n", ":4:", "parsing"},
  };
  for (const Case& c : cases) {
    INFO(c.body);
    const std::string message = refusal(head + c.body);
    CHECK_THAT(message, Contains(c.at));
    CHECK_THAT(message, Contains(c.message));
  }
  // A name taken by another method, at the name
  CHECK_THAT(refusal("name = \"rk4\"\n[runge_kutta]\nA = [[0]]\nb = [1]\n"),
             Contains(":1:8: the name 'rk4' is taken"));
  // Non-ASCII and deep nesting: the scene reader's guard, located
  CHECK_THAT(refusal("name = \"d\\u00e9\"\na" + std::string(80, '.') + "\n"), Contains(":2:"));
}

TEST_CASE(
    "an inconsistent table is accepted with a warning, and so is a claimed order the conditions do "
    "not "
    "give",
    "[unit][method-file]") {
  // c_2 = 1/2 while row 2 of A sums to 2/3
  std::vector<std::string> w = warnings_of(
      "name = \"" + unique_name() +
      "\"\n[runge_kutta]\nc = [0, \"1/2\"]\nA = [[0, 0], [\"2/3\", 0]]\nb = [\"1/4\", \"3/4\"]\n");
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Contains("c_2 = 1/2 is not the sum of row 2 of A, 2/3"));
  // Weights summing to 11/10
  w = warnings_of("name = \"" + unique_name() +
                  "\"\n[runge_kutta]\nA = [[0, 0], [\"2/3\", 0]]\nb = [\"1/4\", \"17/20\"]\n");
  REQUIRE(!w.empty());
  CHECK_THAT(w.back(), Contains("the weights b sum to 11/10, not 1"));
  // Ralston's table claimed to be of order 3: the first failing condition is named
  w = warnings_of(
      "name = \"" + unique_name() +
      "\"\norder = 3\n[runge_kutta]\nA = [[0, 0], [\"2/3\", 0]]\nb = [\"1/4\", \"3/4\"]\n");
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Contains(":2:9: the file claims order 3, the order conditions give 2"));
  CHECK_THAT(w[0], Contains("b_i a_ij c_j = 1/6"));
  // A file read twice (two spellings) is one method
  const fs::path path =
      method_file("name = \"" + unique_name() + "\"\n[runge_kutta]\nA = [[0]]\nb = [1]\n");
  const MethodEntry& first = method_by_name(path.string());
  CHECK(&method_by_name((path.parent_path() / "." / path.filename()).string()) == &first);
}

TEST_CASE("the shelf: 25+ methods, each of the order its source states, measured at that order",
          "[numeric][method-file]") {
  const std::vector<std::string> shelf = shelf_method_names();
  CHECK(shelf.size() >= 25);
  std::vector<std::string> methods;
  for (const std::string& name : shelf) {
    INFO(name);
    std::vector<std::string> warnings;
    const MethodEntry& entry = method_from_file("table:" + name, &warnings);
    CHECK(warnings.empty());  // the claimed order is the conditions' order; the table is consistent
    CHECK(entry.info.formula);
    CHECK(entry.info.source.find("(") != std::string::npos);  // a citation with its year
    methods.push_back(entry.info.name);
  }
  // Measured on the oscillator x'' = -x to T = 10: the global order within 0.2 of the
  // theory's, with no note (0.2 is where the fit itself would add one)
  const auto problem = make_problem("oscillator");
  const ConvergenceResult result =
      run_convergence(convergence_case(*problem, std::nullopt), {methods});
  for (const MethodOrders& o : result.orders) {
    INFO(o.method << ": " << o.global.slope << " " << o.global.note);
    CHECK(std::abs(o.global.slope - o.expected_order) <= 0.2);
    CHECK(o.global.note.empty());
  }
}

TEST_CASE("theory beside measurement: R(z) and the multistep dominant root against measured growth",
          "[numeric][method-file]") {
  // Real-axis thresholds: from the theory (intervals of R or of the root
  // condition) and from runs on x' = -k x, for explicit, implicit and multistep files
  StabilitySettings settings;
  for (const char* name : {"table:ralston", "table:kutta3", "table:ssprk3", "table:rkf45",
                           "table:ab2", "table:ab3", "table:am3", "table:am4"})
    settings.methods.push_back(method_from_file(name).info.name);
  settings.trajectory_kdt.clear();
  const StabilityResult result = run_stability(settings);
  for (const StabilityThreshold& t : result.thresholds) {
    INFO(t.method);
    const MethodInfo& info = method_by_name(t.method).info;
    const double theory =
        std::holds_alternative<ButcherTable>(info.formula->coefficients)
            ? stability_intervals(
                  stability_function(std::get<ButcherTable>(info.formula->coefficients)))
                  .real_limit
            : multistep_theory(std::get<MultistepFormula>(info.formula->coefficients))
                  .intervals.real_limit;
    CHECK_THAT(t.theory_kdt, WithinRel(theory, 1e-6));
    CHECK_THAT(t.measured_kdt, WithinRel(theory, 1e-4));
  }
  // AB3's threshold is 6/11 (Hairer & Wanner II, Fig. V.1.1); AM3's is 6
  for (const StabilityThreshold& t : result.thresholds) {
    if (t.method == "ab3") CHECK_THAT(t.theory_kdt, WithinRel(6.0 / 11.0, 1e-6));
    if (t.method == "am3") CHECK_THAT(t.theory_kdt, WithinRel(6.0, 1e-6));
  }
  // Over the complex plane: |R(z)| of implicit tables equals the measured growth per step
  RegionSettings region;
  region.grid = 21;
  for (const char* name : {"table:gauss2", "table:radau2a3", "table:sdirk2", "table:lobatto3c3"})
    region.methods.push_back(method_from_file(name).info.name);
  for (const MethodRegion& r : run_stability_region(region)) {
    INFO(r.method);
    CHECK(r.largest_deviation < 1e-10);
  }
}

TEST_CASE("describe gives the theory as JSON for scripts: Radau IIA and BDF 2",
          "[unit][method-file]") {
  const std::string radau = describe_json(method_from_file("table:radau2a2"));
  CHECK_THAT(radau, Contains("\"order\": 3"));
  CHECK_THAT(radau, Contains("\"stage_order\": 2"));
  CHECK_THAT(radau, Contains("\"l_stable\": true"));
  CHECK_THAT(radau, Contains("\"real_axis_limit\": \"inf\""));
  // R(z) = (1 + z/3) / (1 - 2z/3 + z^2/6) (Hairer & Wanner II, Table IV.5.5)
  CHECK_THAT(radau, Contains("\"numerator\": [\n      \"1\",\n      \"1/3\"\n    ]"));
  CHECK_THAT(radau,
             Contains("\"denominator\": [\n      \"1\",\n      \"-2/3\",\n      \"1/6\"\n    ]"));
  const std::string bdf2 = describe_json(method_from_file("table:bdf2"));
  CHECK_THAT(bdf2, Contains("\"error_constant\": \"-1/3\""));
  CHECK_THAT(bdf2, Contains("\"zero_stable\": true"));
  const std::string verlet = describe_json(method_by_name("verlet"));
  CHECK_THAT(verlet, Contains("\"kind\": \"none\""));
}
