// ODE files (systems/ode_file.hpp): the equations evaluated as written, the
// Jacobian analytic or by forward differences, parameters overridable, and
// every mistake located at FILE:LINE:COLUMN, the column inside the expression.
#include "systems/ode_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

using namespace stepwise;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

const std::string lotka_volterra = R"(name = "lv"
variables = ["x", "y"]
until = 15.0
[parameters]
a = 1.5
b = 1.0
c = 3.0
d = 1.0
[initial]
x = 10.0
y = "c + 2"
[equations]
x = "a*x - b*x*y"
y = "-c*y + d*x*y"
)";

std::unique_ptr<ReferenceProblem> read(const std::string& text, std::vector<std::string>& notes) {
  return read_ode_text(text, "lv.toml", notes);
}

std::unique_ptr<ReferenceProblem> read(const std::string& text) {
  std::vector<std::string> notes;
  return read(text, notes);
}

// The message of reading `text`, which must be refused
std::string refusal(const std::string& text) {
  try {
    read(text);
  } catch (const OdeFileError& e) {
    return e.what();
  }
  FAIL("accepted: " << text);
  return "";
}

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), with);
}

}  // namespace

TEST_CASE("an ODE file's equations give f(t, y) as written, its initial values from the parameters",
          "[unit][systems][ode-file]") {
  auto p = read(lotka_volterra);
  REQUIRE(p->dimension() == 2);
  CHECK(p->name() == "lv");
  CHECK(p->default_end_time() == 15.0);
  CHECK(p->component_names() == std::vector<std::string>{"x", "y"});
  std::vector<double> y0(2), f(2);
  p->initial_state(y0);
  CHECK(y0 == std::vector<double>{10.0, 5.0});
  p->derivative(0.0, y0, f);
  // x' = 1.5*10 - 10*5 = -35, y' = -3*5 + 10*5 = 35
  CHECK(f == std::vector<double>{-35.0, 35.0});
  CHECK(p->counts().derivative == 1);

  // --param c=4: the equation and the initial value y = c + 2 both follow
  p->set_parameter("c", 4.0);
  p->initial_state(y0);
  CHECK(y0[1] == 6.0);
  p->derivative(0.0, y0, f);
  CHECK(f[1] == -4.0 * 6.0 + 10.0 * 6.0);
  CHECK_THROWS_WITH(p->set_parameter("e", 1.0), Contains("no parameter 'e'"));
}

TEST_CASE(
    "without [jacobian], the Jacobian is forward differences: O(sqrt(eps)) off, n + 1 "
    "evaluations counted",
    "[unit][systems][ode-file]") {
  std::vector<std::string> notes;
  auto p = read(lotka_volterra, notes);
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Contains("forward differences") && Contains("3 derivative evaluations"));
  const std::vector<double> y{2.0, 3.0};
  std::vector<double> J(4);
  p->reset_counts();
  p->jacobian(0.0, y, J);
  CHECK(p->counts().jacobian == 1);
  CHECK(p->counts().derivative == 3);
  // J = [[a - b y, -b x], [d y, -c + d x]] = [[-1.5, -2], [3, -1]]; f is quadratic, so the
  // forward difference is off by h |d2f/dy2| / 2 = h / 2 per entry, h = 1.5e-8 max(|y_j|, 1)
  const double exact[] = {-1.5, -2.0, 3.0, -1.0};
  for (int k = 0; k < 4; ++k) CHECK_THAT(J[k], WithinAbs(exact[k], 1e-7));
}

TEST_CASE(
    "a given [jacobian] is used as written, entries not given are zero, and a wrong one is "
    "a warning",
    "[unit][systems][ode-file]") {
  const std::string with = lotka_volterra +
                           "[jacobian]\n\"dx/dx\" = \"a - b*y\"\n\"dx/dy\" = \"-b*x\"\n"
                           "\"dy/dx\" = \"d*y\"\n\"dy/dy\" = \"-c + d*x\"\n";
  std::vector<std::string> notes;
  auto p = read(with, notes);
  CHECK(notes.empty());
  std::vector<double> J(4);
  p->jacobian(0.0, std::vector<double>{2.0, 3.0}, J);
  CHECK(J == std::vector<double>{-1.5, -2.0, 3.0, -1.0});
  CHECK(p->counts().derivative == 0);

  notes.clear();
  read(replaced(with, "\"dy/dx\" = \"d*y\"\n", ""), notes);
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Contains("warning: [jacobian] dy/dx is 0 (not given)") &&
                           Contains("central differences give 5"));
  notes.clear();
  read(replaced(with, "\"-b*x\"", "\"-b*y\""), notes);
  REQUIRE(notes.size() == 1);
  CHECK_THAT(notes[0], Contains("lv.toml:17:11: warning: [jacobian] dx/dy is -5"));
}

TEST_CASE(
    "[exact] gives y(t), checked at t = 0 against [initial] and in between against the "
    "equations",
    "[unit][systems][ode-file]") {
  const std::string gaussian =
      "name = \"g\"\nvariables = [\"y\"]\nuntil = 2\n[initial]\ny = 1\n[equations]\ny = "
      "\"-2*t*y\"\n[exact]\ny = \"exp(-t^2)\"\n";
  std::vector<std::string> notes;
  auto p = read(gaussian, notes);
  REQUIRE(p->has_exact_solution());
  std::vector<double> y(1);
  p->exact_solution(1.5, y);
  CHECK(y[0] == std::exp(-2.25));
  // the jacobian note only
  CHECK(notes.size() == 1);
  notes.clear();
  read(replaced(gaussian, "exp(-t^2)", "exp(-t^2) + t"), notes);
  REQUIRE(notes.size() == 2);
  CHECK_THAT(notes[0], Contains("lv.toml:9:5: warning: [exact] does not solve [equations]"));
  notes.clear();
  read(replaced(gaussian, "exp(-t^2)", "2*exp(-t^2)"), notes);
  CHECK_THAT(notes[0], Contains("the exact y at t = 0 is 2, the initial value 1"));
}

TEST_CASE("[invariants] are evaluated on any state", "[unit][systems][ode-file]") {
  auto p = read(lotka_volterra + "[invariants]\nV = \"d*x - c*log(x) + b*y - a*log(y)\"\n");
  REQUIRE(p->invariant_names() == std::vector<std::string>{"V"});
  std::vector<double> V(1);
  p->invariants(0.0, std::vector<double>{2.0, 3.0}, V);
  CHECK_THAT(V[0], WithinRel(2.0 - 3.0 * std::log(2.0) + 3.0 - 1.5 * std::log(3.0), 1e-15));
}

TEST_CASE("every mistake in an ODE file is refused at its line and column",
          "[unit][systems][ode-file]") {
  // an unknown name, at its column inside the expression (line 13, its quote at column 5)
  CHECK(refusal(replaced(lotka_volterra, "a*x - b*x*y", "a*x - q*x*y")) ==
        "lv.toml:13:12: [equations] x, column 7 of \"a*x - q*x*y\": unknown name 'q'");
  CHECK_THAT(refusal(replaced(lotka_volterra, "a*x - b*x*y", "a*x - bb*x*y")),
             Contains("unknown name 'bb' (did you mean 'b'?)"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "a*x - b*x*y", "a*(x - b*x*y")),
             Contains("lv.toml:13:18: [equations] x, column 13") && Contains("parenthes"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "a*x - b*x*y", "sin(x)cos(y)")),
             Contains("lv.toml:13:12: [equations] x, column 7"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "a*x - b*x*y", "x, y")),
             Contains("lv.toml:13:5: [equations] x: one expression"));
  // initial values may use the parameters only
  CHECK_THAT(refusal(replaced(lotka_volterra, "\"c + 2\"", "\"x + 2\"")),
             Contains("lv.toml:11:6: [initial] y, column 1") &&
                 Contains("an initial value may use the parameters only"));
  // a variable without an equation, an equation without a variable
  CHECK_THAT(refusal(replaced(lotka_volterra, "y = \"-c*y + d*x*y\"\n", "")),
             Contains("the variable 'y' has no entry in [equations]"));
  CHECK(refusal(replaced(lotka_volterra, "y = \"-c*y + d*x*y\"", "z = \"-c*y + d*x*y\"")) ==
        "lv.toml:14:1: 'z' in [equations] is not a variable (did you mean 'x'?); the variables are "
        "x, y");
  // names
  CHECK_THAT(refusal(replaced(lotka_volterra, "a = 1.5", "x = 1.5")),
             Contains("lv.toml:5:1: the name 'x' is used twice"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "a = 1.5", "t = 1.5")),
             Contains("lv.toml:5:1: 't' is the time"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "[\"x\", \"y\"]", "[\"x\", \"exp\"]")),
             Contains("lv.toml:2:19: 'exp' is a function"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "until = 15.0\n", "")),
             Contains("lv.toml:1:1: an ODE file needs 'until'"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "until = 15.0", "until = -1")),
             Contains("lv.toml:3:9: 'until', the default end time, must be positive"));
  CHECK_THAT(refusal(replaced(lotka_volterra, "until = 15.0", "untill = 15.0")),
             Contains("lv.toml:3:1: unknown key 'untill' (did you mean 'until'?)"));
  // values not finite at t = 0
  CHECK(refusal(replaced(lotka_volterra, "a*x - b*x*y", "log(-x)")) ==
        "lv.toml:13:5: x' = log(-x) is nan at t = 0");
  CHECK_THAT(refusal(replaced(lotka_volterra, "\"c + 2\"", "\"1/(c - 3)\"")),
             Contains("lv.toml:11:5: the initial value of y is inf"));
  // Jacobian entries name two variables
  CHECK_THAT(refusal(lotka_volterra + "[jacobian]\n\"dx/dz\" = \"1\"\n"),
             Contains("lv.toml:16:1: a [jacobian] entry is named \"d<variable>/d<variable>\""));
  // a control character would end the expression early inside muparser (written as an
  // escape, so the place is the string's start)
  CHECK_THAT(refusal(replaced(lotka_volterra, "a*x - b*x*y", "a*x\\u0000 - b")),
             Contains("lv.toml:13:5: [equations] x, column 4: a control character"));
  // a long expression is quoted around the fault only
  std::string sum = "x";
  for (int i = 0; i < 200; ++i) sum += "+x";
  const std::string message = refusal(replaced(lotka_volterra, "a*x - b*x*y", sum + "+q"));
  CHECK_THAT(message, Contains("column 403 of \"...+x+x") && Contains("+x+q\": unknown name 'q'"));
  CHECK(message.size() < 200);
  // TOML itself
  CHECK_THAT(refusal("name = \"x\nvariables = 3\n"), Contains("lv.toml:1:"));
}

TEST_CASE("a parameter may be an expression of numbers, and a bad one is located",
          "[unit][systems][ode-file]") {
  auto p = read(replaced(lotka_volterra, "c = 3.0", "c = \"8/3\""));
  CHECK(p->parameter("c") == 8.0 / 3.0);
  CHECK_THAT(refusal(replaced(lotka_volterra, "c = 3.0", "c = \"8/\"")),
             Contains("lv.toml:7:8: parameter 'c', column 3"));
}
