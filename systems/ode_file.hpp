#pragma once
// A user's own ODE from a file: a problem argument that names an existing
// .toml file ("lotka-volterra.toml"), or a shipped one ("ode:lorenz"), is
// read as a ReferenceProblem and takes part in every experiment a built-in
// problem does.
//
//   name = "lotka-volterra"          # required: a word, shown in tables and figures
//   description = "predator and prey"
//   variables = ["x", "y"]           # the state, in this order
//   until = 15.0                     # the default end time T (from t = 0)
//   [parameters]                     # overridable with --param a=1.2
//   a = 1.5
//   [initial]                        # a number, or an expression of the parameters
//   x = 10.0
//   [equations]                      # x' as an expression of t, the variables, the parameters
//   x = "a*x - b*x*y"
//   [exact]                          # optional: y(t) of every variable, for errors without a
//   reference [jacobian]                       # optional: "dx/dy" = "-b*x"; entries not given are
//   0 [invariants]                     # optional: quantities the solution keeps, e.g. an energy
//
// Expressions are compiled once by muparser (bytecode) with sin, cos, tan,
// exp, log (natural), log10, sqrt, pow, abs, min, max, sign, the hyperbolic
// and inverse functions, the ternary a ? b : c, and the constants _pi, _e.
// Every mistake is an OdeFileError "FILE:LINE:COLUMN: what", the column that
// of the offending character inside the expression where there is one.
// Without [jacobian], implicit methods get forward differences, with step
// h_j = sqrt(eps) max(|y_j|, 1) and n derivative evaluations (counted) per
// Jacobian; a given [jacobian] or [exact] is checked against differences of
// the equations at t = 0, and a mismatch is a warning.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "reference_problem.hpp"

namespace stepwise {

class OdeFileError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The problem of an ODE file's text; `file` names it in messages.  Notes
// about how it is evaluated and warnings about its content are appended to
// `notes`.
std::unique_ptr<ReferenceProblem> read_ode_text(std::string_view text, const std::string& file,
                                                std::vector<std::string>& notes);

// The problem of an ODE file (at most 1 MiB).
std::unique_ptr<ReferenceProblem> read_ode_file(const std::filesystem::path& path,
                                                std::vector<std::string>& notes);

}  // namespace stepwise
