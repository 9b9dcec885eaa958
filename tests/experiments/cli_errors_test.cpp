// Bad input on the command line and in scene files, through the built
// `stepwise`: each class of mistake gets a message naming it, exit status 2
// and no output (not even the --out folder).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "run_stepwise.hpp"

using namespace stepwise::testing;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

struct Case {
  std::vector<std::string> arguments;  // "OUT" stands for the output folder
  std::string message;                 // a part of what stderr must say
};

const std::string scenes = std::string(STEPWISE_SOURCE_DIR) + "/experiments/scenes/";
const std::string pendulum = scenes + "pendulum.toml";

// Runs every case: exit status 2, the message, and no output folder
void check_refused(const std::string& name, const std::vector<Case>& cases) {
  const fs::path folder = scratch(name);
  for (const Case& c : cases) {
    const fs::path out = folder / "out";
    std::vector<std::string> arguments;
    std::string shown = "stepwise";
    for (const std::string& a : c.arguments) {
      arguments.push_back(a == "OUT" ? out.string() : a);
      shown += " " + a;
    }
    INFO(shown);
    const Run run = run_stepwise(arguments);
    CHECK(run.ended.exited);
    CHECK(run.ended.status == 2);
    CHECK_THAT(run.errors, Contains(c.message));
    CHECK_FALSE(fs::exists(out));
  }
}

}  // namespace

TEST_CASE("an unknown command is named, with the nearest one, exit 2", "[unit][cli]") {
  check_refused("command",
                {
                    {{"foo"}, "unknown command 'foo'"},
                    {{"simulat", pendulum}, "unknown command 'simulat' (did you mean 'simulate'?)"},
                    {{"convergence", "--problem", "dahlquist", "--method", "euler", "--out", "OUT",
                      "--bogus"},
                     "--bogus"},
                });
}

TEST_CASE("unknown methods and problems are refused with the nearest name, exit 2, no output",
          "[unit][cli]") {
  check_refused(
      "names",
      {
          {{"convergence", "--problem", "dahlqist", "--method", "euler", "--out", "OUT"},
           "unknown problem 'dahlqist' (did you mean 'dahlquist'?)"},
          {{"convergence", "--problem", "dahlquist", "--method", "eulr", "--out", "OUT"},
           "unknown method 'eulr' (did you mean 'euler'?)"},
          {{"stability", "--method", "rk4,hune", "--out", "OUT"},
           "unknown method 'hune' (did you mean 'heun'?)"},
          {{"simulate", pendulum, "--method", "rk44", "--out", "OUT"},
           "unknown method 'rk44' (did you mean 'rk4'?)"},
          {{"solve", "--problem", "keplr", "--method", "rk4", "--dt", "0.01", "--out", "OUT"},
           "unknown problem 'keplr' (did you mean 'kepler'?)"},
          {{"work-precision", "--problem", "kepler", "--method", "dopri", "--out", "OUT"},
           "unknown method 'dopri' (did you mean 'dopri5'?)"},
          {{"step-limit", pendulum, "--method", "eulr", "--out", "OUT"},
           "unknown method 'eulr' (did you mean 'euler'?)"},
          {{"solve", "--problem", "dahlquist", "--param", "kk=1", "--method", "rk4", "--dt", "0.1",
            "--out", "OUT"},
           "no parameter 'kk' (did you mean 'k'?)"},
      });
}

TEST_CASE("dt <= 0, until <= 0 and tolerances <= 0 are refused, exit 2, no output", "[unit][cli]") {
  check_refused(
      "non-positive",
      {
          {{"simulate", pendulum, "--dt", "0", "--out", "OUT"},
           "--dt must be finite and > 0, not 0"},
          {{"simulate", pendulum, "--dt", "-0.01", "--out", "OUT"}, "--dt must be finite and > 0"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--dt", "-1", "--out", "OUT"},
           "dt must be finite and > 0"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--dt-min", "-1", "--out",
            "OUT"},
           "--dt-min must be finite and > 0, not -1"},
          {{"work-precision", "--problem", "kepler", "--method", "rk4", "--dt-max", "0", "--out",
            "OUT"},
           "--dt-max must be finite and > 0, not 0"},
          {{"simulate", pendulum, "--until", "0", "--out", "OUT"},
           "--until must be finite and > 0, not 0"},
          {{"simulate", pendulum, "--until", "inf", "--out", "OUT"},
           "--until: must be a decimal number, not 'inf'"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--until", "-1", "--out",
            "OUT"},
           "--until must be finite and > 0, not -1"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--dt", "0.01", "--until", "0",
            "--out", "OUT"},
           "--until must be finite and > 0, not 0"},
          {{"work-precision", "--problem", "kepler", "--method", "rk4", "--until", "-2", "--out",
            "OUT"},
           "--until must be finite and > 0"},
          {{"simulate", pendulum, "--method", "dopri5", "--rtol", "0", "--out", "OUT"},
           "--rtol must be finite and > 0, not 0"},
          {{"simulate", pendulum, "--method", "dopri5", "--atol", "-1e-9", "--out", "OUT"},
           "--atol must be finite and > 0"},
          {{"solve", "--problem", "kepler", "--method", "dopri5", "--rtol", "0", "--out", "OUT"},
           "method 'dopri5': --rtol must be finite and > 0, not 0"},
          {{"work-precision", "--problem", "kepler", "--method", "dopri5", "--tol-min", "-1",
            "--out", "OUT"},
           "0 < --tol-min <= --tol-max < 1"},
          {{"stability", "--method", "euler", "--k", "0", "--out", "OUT"},
           "--k must be finite and > 0"},
          {{"stability", "--method", "euler", "--trajectory-kdt", "1,-1", "--out", "OUT"},
           "--trajectory-kdt must be finite and > 0, not -1"},
      });
}

TEST_CASE("a fixed-step method given tolerances and an adaptive one given dt are refused, exit 2",
          "[unit][cli]") {
  check_refused(
      "wrong-kind",
      {
          {{"simulate", pendulum, "--method", "rk4", "--rtol", "1e-6", "--out", "OUT"},
           "'rk4' takes a fixed step: give --dt, not --rtol/--atol"},
          {{"simulate", pendulum, "--method", "gsl:rk8pd", "--dt", "0.01", "--rtol", "1e-6",
            "--out", "OUT"},
           "'gsl:rk8pd' takes a fixed step or tolerances: give --dt or --rtol/--atol, not both"},
          {{"solve", "--problem", "kepler", "--method", "gsl:rk8pd", "--out", "OUT"},
           "'gsl:rk8pd' takes a fixed step or tolerances: give --dt or --rtol/--atol"},
          {{"simulate", pendulum, "--method", "rk4", "--dt", "0.01", "--rtol", "1e-6", "--out",
            "OUT"},
           "'rk4' takes a fixed step: give --dt, not --rtol/--atol"},
          {{"simulate", pendulum, "--method", "cvode:adams", "--dt", "0.01", "--out", "OUT"},
           "'cvode:adams' is adaptive: give --rtol/--atol, not --dt"},
          {{"simulate", pendulum, "--method", "cvode:bdf", "--dt", "0.01", "--out", "OUT"},
           "'cvode:bdf' is adaptive"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--atol", "1e-9", "--out", "OUT"},
           "'rk4' takes a fixed step"},
          {{"solve", "--problem", "kepler", "--method", "cvode:bdf", "--dt", "0.01", "--out",
            "OUT"},
           "'cvode:bdf' is adaptive"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--out", "OUT"},
           "'rk4' takes a fixed step: give --dt"},
          {{"stability", "--method", "euler,cvode:bdf", "--out", "OUT"}, "'cvode:bdf' is adaptive"},
          {{"step-limit", pendulum, "--method", "cvode:adams", "--out", "OUT"},
           "'cvode:adams' is adaptive"},
      });
}

TEST_CASE("an output folder that cannot be created or written is refused, exit 2", "[unit][cli]") {
  const fs::path folder = scratch("unwritable");
  const fs::path file = write_text(folder / "a-file", "in the way\n");
  check_refused(
      "unwritable-runs",
      {
          {{"simulate", pendulum, "--until", "0.1", "--out", file.string()},
           "cannot create output folder"},
          {{"simulate", pendulum, "--until", "0.1", "--out", (file / "sub").string()},
           "cannot create output folder"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--out",
            "/proc/stepwise-out"},
           "cannot create output folder '/proc/stepwise-out'"},
          {{"stability", "--method", "euler", "--out", "/proc/stepwise-out"},
           "cannot create output folder"},
          {{"report", "--quick", "--no-figures", "--quiet", "--out", "/proc/stepwise-out"},
           "cannot create output folder"},
      });
  CHECK(read_text(file) == "in the way\n");
}

TEST_CASE("non-numeric values and negative or zero counts are refused, exit 2, no output",
          "[unit][cli]") {
  check_refused(
      "non-numeric",
      {
          {{"simulate", pendulum, "--dt", "abc", "--out", "OUT"},
           "--dt: must be a decimal number, not 'abc'"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--until", "x", "--out",
            "OUT"},
           "--until: must be a decimal number, not 'x'"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--points", "many",
            "--out", "OUT"},
           "--points: must be a whole decimal number, not 'many'"},
          {{"stability", "--method", "euler", "--k", "ten", "--out", "OUT"},
           "--k: must be a decimal number, not 'ten'"},
          {{"solve", "--problem", "dahlquist", "--param", "k=fast", "--method", "rk4", "--dt",
            "0.1", "--out", "OUT"},
           "--param k: 'fast' is not a number"},
          {{"simulate", pendulum, "--output-every", "-3", "--out", "OUT"},
           "--output-every: must be a whole number >= 1, not '-3'"},
          {{"simulate", pendulum, "--output-every", "0", "--out", "OUT"}, "--output-every"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--dt", "0.01", "--max-steps", "-1",
            "--out", "OUT"},
           "--max-steps: must be a whole number >= 1"},
          {{"step-limit", pendulum, "--method", "euler", "--until", "0", "--out", "OUT"},
           "--until must be finite and > 0, not 0"},
          // Hex and counts beyond 2^64 - 1 were read as numbers, or saturated
          {{"simulate", pendulum, "--dt", "0x10", "--out", "OUT"},
           "--dt: must be a decimal number, not '0x10'"},
          {{"simulate", pendulum, "--output-every", "18446744073709551616", "--out", "OUT"},
           "--output-every: must be at most 18446744073709551615"},
          {{"convergence", "--problem", "dahlquist", "--method", "euler", "--points", "0x10",
            "--out", "OUT"},
           "--points: must be a whole decimal number, not '0x10'"},
          {{"solve", "--problem", "dahlquist", "--method", "cvode:bdf", "--rtol", "1e-4",
            "--setting", "max_order=0x3", "--out", "OUT"},
           "setting max_order = '0x3' is not a number"},
          {{"solve", "--problem", "dahlquist", "--param", "k=0x10", "--method", "rk4", "--dt",
            "0.1", "--out", "OUT"},
           "--param k: '0x10' is not a number"},
      });
}

TEST_CASE("a setting the method does not take is refused, naming the ones it takes, exit 2",
          "[unit][cli]") {
  check_refused(
      "settings",
      {
          {{"solve", "--problem", "dahlquist", "--method", "rk4", "--dt", "0.1", "--setting",
            "linear_solver=sparse", "--out", "OUT"},
           "method 'rk4' has no setting 'linear_solver' (it takes none)"},
          {{"simulate", pendulum, "--method", "backward-euler", "--dt", "1e-2", "--setting",
            "preconditoner=jacobi", "--out", "OUT"},
           "method 'backward-euler' has no setting 'preconditoner' (did you mean "
           "'preconditioner'?); "
           "its settings are linear_solver preconditioner linear_rtol jacobian memory_limit "
           "newton_rtol newton_atol"},
          {{"simulate", pendulum, "--method", "linearized-backward-euler", "--dt", "1e-2",
            "--setting", "newton_rtol=1e-8", "--out", "OUT"},
           "its settings are linear_solver preconditioner linear_rtol jacobian memory_limit\n"},
          {{"solve", "--problem", "dahlquist", "--method", "gsl:rk4", "--dt", "0.1", "--setting",
            "max_order=2", "--out", "OUT"},
           "method 'gsl:rk4' has no setting 'max_order'; its settings are initial_step"},
          {{"work-precision", "--problem", "damped-oscillator", "--method", "rk4,cvode:bdf",
            "--setting", "max_ordr=2", "--out", "OUT"},
           "none of the methods rk4, cvode:bdf takes the setting 'max_ordr' (did you mean "
           "'max_order'?); their settings are linear_solver max_order"},
      });
}

TEST_CASE("runs and sweeps beyond the step budget are refused before any work, exit 2",
          "[unit][cli]") {
  // A mistyped exponent must not start a run of 1e13 steps or overflow a step count
  check_refused(
      "budget",
      {
          {{"simulate", pendulum, "--dt", "1e-12", "--out", "OUT"},
           "more than the 100000000 allowed"},
          {{"solve", "--problem", "kepler", "--method", "rk4", "--dt", "1e-300", "--out", "OUT"},
           "more than the 100000000 allowed"},
          {{"convergence", "--problem", "kepler", "--method", "rk4", "--dt-min", "1e-300", "--out",
            "OUT"},
           "give a larger --dt-min"},
          {{"convergence", "--problem", "kepler", "--method", "rk4", "--points", "100000", "--out",
            "OUT"},
           "--points must be at most 1000"},
          {{"work-precision", "--problem", "kepler", "--method", "dopri5", "--per-decade",
            "1000000000", "--out", "OUT"},
           "--per-decade must be at most 100"},
          {{"stability", "--method", "euler", "--points", "1000000000", "--out", "OUT"},
           "--points must be at most 100000"},
      });
}

TEST_CASE("every class of bad scene is located (file:line:column) and refused, exit 2, no output",
          "[unit][cli][scene]") {
  const fs::path folder = scratch("scenes");
  const std::string two = "[[particles]]\nposition = [0, 0]\n[[particles]]\nposition = [1, 0]\n";
  struct Bad {
    std::string name, text, message;  // message: what follows "FILE:"
  };
  const std::vector<Bad> bad = {
      {"malformed", "dimension = 2\n[[particles]\n", "2:"},
      {"garbage",
       std::string("\x7f"
                   "ELF\x02\x01\x00\xff\xfe\x00",
                   10),
       "1:"},
      {"empty", "", "1:1: the scene has no particles"},
      {"unknown-key", two + "[[springs]]\nbetween = [0, 1]\nstifness = 1\n",
       "7:1: unknown key 'stifness' in [[springs]] (did you mean 'stiffness'?)"},
      {"wrong-type", "[[particles]]\nposition = [0, 0]\nmass = \"heavy\"\n",
       "3:8: 'mass' must be a number, not a string"},
      {"wrong-length", "[[particles]]\nposition = [0, 0, 1]\n",
       "2:12: 'position' must have 2 numbers"},
      {"non-finite", "[[particles]]\nposition = [0, nan]\n", "2:16: 'position' must be finite"},
      {"negative-mass", "[[particles]]\nposition = [0, 0]\nmass = -1\n",
       "3:8: 'mass' must be >= 0"},
      {"zero-mass", "[[particles]]\nposition = [0, 0]\nmass = 0\n",
       "3:8: 'mass' must be > 0 on a free particle"},
      {"negative-stiffness", two + "[[springs]]\nbetween = [0, 1]\nstiffness = -5\n",
       "7:13: 'stiffness' must be >= 0"},
      {"index-out-of-range", two + "[[springs]]\nbetween = [0, 7]\nstiffness = 1\n",
       "6:15: particle 7 does not exist (there are 2, numbered from 0)"},
      {"index-not-integer", two + "[[springs]]\nbetween = [0, 0.5]\nstiffness = 1\n",
       "6:15: particle must be an integer"},
      {"self-loop", two + "[[springs]]\nbetween = [1, 1]\nstiffness = 1\n",
       "6:11: a spring needs two different particles"},
      {"too-large",
       "[[cloths]]\nrows = 100000\ncolumns = 100000\ncorner = [0, 0]\nedge_u = [1, 0]\n"
       "edge_v = [0, 1]\nstiffness = 1\n",
       "1:1: the scene would have more than 4000000 particles (the limit)"},
      {"non-ascii", "[[particles]]\nposition = [0, 0]\nmass = 1 \xc2\xa7\n",
       "3:10: a non-ASCII character"},
  };
  for (const Bad& b : bad) {
    const fs::path scene = write_text(folder / (b.name + ".toml"), b.text);
    const fs::path out = folder / ("out-" + b.name);
    INFO(b.name);
    for (const std::string command : {"simulate", "step-limit"}) {
      std::vector<std::string> arguments{command, scene.string(), "--out", out.string()};
      if (command == "step-limit")
        arguments.insert(arguments.end(), {"--method", "euler"});
      else
        arguments.insert(arguments.end(), {"--dt", "0.01", "--until", "1"});
      const Run run = run_stepwise(arguments);
      CHECK(run.ended.status == 2);
      CHECK_THAT(run.errors, Contains(scene.string() + ":" + b.message));
      CHECK_FALSE(fs::exists(out));
    }
  }
}

TEST_CASE("dense matrices that would exceed memory_limit are refused before they are allocated",
          "[unit][cli][memory]") {
  // A 64 x 65 cloth: 24948 states, so one dense n x n matrix is 4.6 GiB; CVODE's
  // default dense solver reached 9.8 GB before giving any output
  const fs::path folder = scratch("memory-scene");
  const fs::path cloth =
      write_text(folder / "cloth64.toml",
                 "dimension = 3\n[[cloths]]\nrows = 64\ncolumns = 65\ncorner = [0, 0, 0]\n"
                 "edge_u = [1, 0, 0]\nedge_v = [0, 0, 1]\nmass = 0.01\nstiffness = 500.0\n"
                 "pinned = [[0, 0], [0, 64]]\n");
  const std::vector<std::string> tolerances{"--rtol", "1e-4", "--atol", "1e-6", "--until", "0.01"};
  const auto simulate = [&](const std::string& method, std::vector<std::string> extra) {
    std::vector<std::string> a{"simulate", cloth.string(), "--method", method, "--out", "OUT"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  check_refused(
      "memory",
      {
          {simulate("cvode:bdf", tolerances),
           "method 'cvode:bdf' would need about 9.27 GiB for its dense matrices (2 of 24948 x "
           "24948 "
           "doubles), above the memory_limit of 2 GiB: use the setting linear_solver=klu"},
          {simulate("gsl:msbdf", tolerances), "method 'gsl:msbdf' would need about 18.5 GiB"},
          {simulate("arkode:dirk:TRBDF2_3_3_2", {"--dt", "1e-3", "--until", "0.01"}),
           "method 'arkode:dirk:TRBDF2_3_3_2' would need about 9.27 GiB"},
          {simulate("backward-euler",
                    {"--dt", "1e-3", "--until", "0.01", "--setting", "linear_solver=dense"}),
           "the dense linear solver of this implicit method would need about 13.9 GiB"},
          {simulate("cvode:bdf",
                    {"--rtol", "1e-4", "--until", "0.01", "--setting", "memory_limit=4GiB"}),
           "above the memory_limit of 4 GiB"},
          {simulate("cvode:bdf",
                    {"--rtol", "1e-4", "--until", "0.01", "--setting", "memory_limit=lots"}),
           "memory_limit must be a size in bytes (or with KiB, MiB or GiB), not 'lots'"},
      });
}
