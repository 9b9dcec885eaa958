#pragma once
// Pieces every solve shares, whoever implements the method: the divergence
// test and the measurement of cost (evaluations, time).

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "integrator.hpp"

namespace stepwise {

// Divergence: some y_i is not finite, or |y_i| exceeds
//   bound = min(divergence_factor * max(1, max_i |y0_i|), largest_magnitude)
// (the product may overflow to inf; the bound is then largest_magnitude, and
// a non-finite entry is divergence whatever y0 was).
class DivergenceGuard {
 public:
  DivergenceGuard(std::span<const double> y0, const SolveOptions& options);
  bool diverged(std::span<const double> y) const;
  // The same test on the system's threads (OdeSystem::for_each_part), each
  // piece where the derivative wrote it: whether any entry fails does not
  // depend on the split
  bool diverged(const OdeSystem& system, std::span<const double> y) const;
  double bound() const { return bound_; }

 private:
  double bound_;
};

// Wall time and the system's evaluation counts over one solve.
class SolveMeter {
 public:
  explicit SolveMeter(const OdeSystem& system);
  // Fills rhs_evals, jacobian_evals and wall_seconds.
  void finish(SolveStatistics& statistics) const;

 private:
  const OdeSystem& system_;
  EvaluationCounts start_counts_;
  std::chrono::steady_clock::time_point start_time_;
};

// The message for a diverged state: "state diverged at t = ..., step ...".
std::string divergence_message(double t, std::uint64_t step, double bound);

// A setting's value, if given (check_request has refused unknown names).
std::optional<std::string> setting(const SolveOptions& options, const char* key);
// Whether `text` is a decimal number: [+-] digits [. digits] [e [+-] digits]
// (strtod also reads 0x10 and inf, which no setting means).
bool decimal_syntax(std::string_view text);
// The whole of `text` as a decimal number, if it is one.
std::optional<double> parse_number(const std::string& text);
// A setting that must be a number in (0, below): `fallback` if not given,
// UsageError if it is not such a number.
double positive_setting(const SolveOptions& options, const char* key, double fallback,
                        double below = INFINITY);

// Dense matrices grow with the square of the state: `matrices` of n x n
// doubles are refused before they are allocated when they need more than the
// setting memory_limit (bytes, or with a KiB, MiB or GiB suffix; default
// 2 GiB), with the estimate and `instead`, what to use for a system this size.
// `who` names it in the message ("method 'cvode:bdf'").
void check_dense_memory(const std::string& who, const SolveOptions& options, std::size_t n,
                        double matrices, const std::string& instead);

}  // namespace stepwise
