// A lecturer's ODE file through every subcommand of the built `stepwise`
// that takes a problem, as a built-in problem goes; its mistakes refused
// with their place and exit status 2, nothing written.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "run_stepwise.hpp"

using namespace stepwise::testing;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string lotka_volterra = R"(name = "my-predators"
variables = ["x", "y"]
until = 5.0
[parameters]
a = 1.5
b = 1.0
c = 3.0
d = 1.0
[initial]
x = 10.0
y = 5.0
[equations]
x = "a*x - b*x*y"
y = "-c*y + d*x*y"
)";

}  // namespace

TEST_CASE("an ODE file takes part in every subcommand that takes a problem", "[cli][ode-file]") {
  const fs::path folder = scratch("ode-file-everywhere");
  const std::string file = write_text(folder / "predators.toml", lotka_volterra).string();
  const std::string linear = std::string(STEPWISE_SOURCE_DIR) + "/systems/odes/two-rates.toml";
  const fs::path out = folder / "out";
  struct Case {
    std::vector<std::string> arguments;
    std::string output;  // a file of the run that must name the problem
    std::string name;
  };
  const std::vector<Case> cases = {
      {{"convergence", "--problem", file, "--method", "rk4,heun", "--dt-max", "0.05", "--points",
        "4", "--out", (out / "c").string()},
       "c/convergence.csv",
       "my-predators"},
      {{"convergence", "--problem", "ode:gaussian", "--method", "rk4", "--out",
        (out / "e").string()},
       "e/convergence.csv",
       "gaussian"},
      {{"work-precision", "--problem", file, "--method", "rk4,dopri5", "--param", "a=1.2", "--out",
        (out / "w").string()},
       "w/work_precision.csv",
       "my-predators"},
      {{"solve", "--problem", file, "--method", "backward-euler", "--dt", "0.01", "--frame-dt",
        "0.5", "--out", (out / "v").string()},
       "v/summary.json",
       "my-predators"},
      {{"stability", "--problem", linear, "--method", "euler,rk4", "--out", (out / "s").string()},
       "s/problem_thresholds.csv",
       "two-rates"},
  };
  for (const Case& c : cases) {
    INFO(c.arguments[0] << " " << c.arguments[2]);
    const Run run = run_stepwise(c.arguments);
    CHECK(run.ended.exited);
    CHECK(run.ended.status == 0);
    INFO(run.errors);
    CHECK_THAT(read_text(out / c.output), Contains(c.name));
  }
  // The solve's trajectory: t, then the variables by name, a row every 0.5
  const std::string trajectory = read_text(out / "v/trajectory.csv");
  CHECK(trajectory.rfind("t,x,y\n0,10,5\n0.5,", 0) == 0);
  CHECK_THAT(trajectory, Contains("\n5,"));
  // no [jacobian]: backward Euler's finite differences are stated
  const Run noted = run_stepwise({"solve", "--problem", file, "--method", "backward-euler", "--dt",
                                  "0.1", "--out", (out / "n").string()});
  CHECK_THAT(noted.errors, Contains("stepwise: note: ") && Contains("forward differences"));
}

TEST_CASE("a mistake in an ODE file is refused with its place, exit status 2, nothing written",
          "[cli][ode-file]") {
  const fs::path folder = scratch("ode-file-mistakes");
  std::string text = lotka_volterra;
  text.replace(text.find("a*x - b*x*y"), 11, "a*x - b*x*z");
  const std::string file = write_text(folder / "typo.toml", text).string();
  const fs::path out = folder / "out";
  const Run run = run_stepwise(
      {"solve", "--problem", file, "--method", "rk4", "--dt", "0.01", "--out", out.string()});
  CHECK(run.ended.exited);
  CHECK(run.ended.status == 2);
  CHECK_THAT(run.errors, Contains(file + ":13:16: [equations] x, column 11 of \"a*x - b*x*z\": "
                                         "unknown name 'z'"));
  CHECK_FALSE(fs::exists(out));

  const Run unknown = run_stepwise(
      {"convergence", "--problem", "ode:lorentz", "--method", "rk4", "--out", out.string()});
  CHECK(unknown.ended.status == 2);
  CHECK_THAT(unknown.errors, Contains("did you mean 'ode:lorenz'?"));
  const std::string good = write_text(folder / "good.toml", lotka_volterra).string();
  const Run parameter = run_stepwise({"solve", "--problem", good, "--method", "rk4", "--dt", "0.01",
                                      "--param", "e=1", "--out", out.string()});
  CHECK(parameter.ended.status == 2);
  CHECK_THAT(parameter.errors, Contains("my-predators has no parameter 'e'"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("simulate --frame-dt gives evenly spaced frames from an adaptive run",
          "[cli][simulate]") {
  const fs::path folder = scratch("frame-dt");
  const std::string scene = std::string(STEPWISE_SOURCE_DIR) + "/experiments/scenes/spring.toml";
  const Run run = run_stepwise({"simulate", scene, "--method", "dopri5", "--rtol", "1e-6", "--atol",
                                "1e-9", "--until", "1", "--frame-dt", "0.25", "--quiet", "--out",
                                (folder / "out").string()});
  REQUIRE(run.ended.status == 0);
  const std::string energy = read_text(folder / "out/energy.csv");
  // one energy row per frame: t = 0, 0.25, 0.5, 0.75, 1
  for (const char* t : {"\n0,", "\n0.25,", "\n0.5,", "\n0.75,", "\n1,"})
    CHECK_THAT(energy, Contains(t));
  CHECK(std::count(energy.begin(), energy.end(), '\n') == 6);
  const Run both = run_stepwise({"simulate", scene, "--frame-dt", "0.25", "--output-every", "2",
                                 "--out", (folder / "both").string()});
  CHECK(both.ended.status == 2);
  CHECK_FALSE(fs::exists(folder / "both"));
}
