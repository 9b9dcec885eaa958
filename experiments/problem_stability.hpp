#pragma once
// The largest stable fixed step of each method on a problem's own linear
// part: a user's linear ODE (y' = J y + c), or the linearization of any
// problem at its start.
// Theory: the eigenvalues lambda_i of J = df/dy at (0, y0); a method whose
// R(z) is known is stable at h while |R(lambda_i h)| <= 1 for every i.
// Measured: the method on e' = J e.  For a one-step method, the spectral
// radius of its step matrix S (one step from each unit vector); for a
// multistep formula, the growth g = (|e_2M| / |e_M|)^(1/M) from a start that
// excites every mode (after its settle, stability.hpp's growth_window);
// stable while the growth is <= 1.  Both are bisected in x = h rho(J), rho
// the spectral radius, as the Dahlquist experiment bisects k dt.  A mode
// with Re(lambda) > 0 grows whatever the method: nothing is measured then,
// and the theory is that of the other modes.
// A problem whose Jacobian changes (J at the start differs from J at another
// state) is not linear: the threshold is then that of its linearization at
// the start, and says so.

#include <complex>
#include <string>
#include <vector>

#include "../systems/reference_problem.hpp"
#include "output/output_files.hpp"

namespace stepwise {

struct ProblemStabilitySettings {
  std::vector<std::string> methods;
  int steps = 200;  // M
};

struct ProblemThreshold {
  std::string method;
  double theory_dt = 0.0;    // NaN where R(z) is unknown; inf when no eigenvalue limits it
  double measured_dt = 0.0;  // inf: never grows up to h rho = 1000; NaN: a mode grows by itself
};

struct ProblemStabilityResult {
  std::string problem;
  std::vector<std::complex<double>> eigenvalues;  // of J at the start
  double spectral_radius = 0.0;
  bool linear = true;
  std::vector<ProblemThreshold> thresholds;
  std::vector<std::string> warnings;
};

// UsageError for a problem of more than 200 components (a dense eigenproblem
// and M dense products per probe) or one whose J is zero.
ProblemStabilityResult run_problem_stability(const ReferenceProblem& problem,
                                             const ProblemStabilitySettings& settings);

// problem_thresholds.csv, eigenvalues.csv and stability.json into the folder (not committed).
void write_problem_stability(const ProblemStabilityResult& result,
                             const ProblemStabilitySettings& settings, OutputFolder& folder);

}  // namespace stepwise
