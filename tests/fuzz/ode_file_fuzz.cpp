// libFuzzer target for the ODE-file reader: any bytes are either a problem
// or a located OdeFileError, never a crash, a leak, undefined behaviour,
// another exception or a hang.  A problem that reads is evaluated: its
// initial state, derivative, Jacobian (analytic or by differences), exact
// solution and invariants, and a parameter changed.  Built only with
// -DSTEPWISE_FUZZ=ON and clang; see scripts/run-fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "systems/ode_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stepwise;
  std::vector<std::string> notes;
  std::unique_ptr<ReferenceProblem> problem;
  try {
    problem = read_ode_text(std::string_view(reinterpret_cast<const char*>(data), size),
                            "fuzz.toml", notes);
  } catch (const OdeFileError&) {
    return 0;
  }
  const std::size_t n = problem->dimension();
  std::vector<double> y(n), dydt(n);
  problem->initial_state(y);
  problem->derivative(0.5, y, dydt);
  if (n <= 64) {
    std::vector<double> J(n * n);
    problem->jacobian(0.5, y, J);
  }
  if (problem->has_exact_solution()) problem->exact_solution(0.5, y);
  std::vector<double> invariants(problem->invariant_names().size());
  problem->invariants(0.5, y, invariants);
  if (!problem->parameters().empty()) {
    try {
      problem->set_parameter(problem->parameters().front().name, 2.0);
    } catch (const std::invalid_argument&) {  // not finite at t = 0 with it: refused, kept
    }
  }
  return 0;
}
