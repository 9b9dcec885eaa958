#pragma once
// `solve`: one reference problem, one method, its final state against the
// reference where there is one, and what it cost.  Writes, complete or not
// at all:
//   final_state.csv  component, name, value, reference, abs_error
//   trajectory.csv   t and every component by name, at the output times or
//                    every output_every steps (the first and last state always)
//   invariants.csv   t and each invariant of the problem, at the same times
//                    (for a problem that has invariants)
//   summary.json     the request, the statistics, the largest error, the
//                    significant correct digits (over the components the
//                    problem's source takes them over), each invariant's
//                    drift and the warnings
// Without an exact or published reference at T the reference is solved
// (reference_state.hpp), and its own error is stated.
// A solve whose final state leaves the problem's domain (a negative
// concentration; ReferenceProblem::domain_violation) ends as it ended, with
// a warning.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "output/output_files.hpp"
#include "reference_state.hpp"
#include "request.hpp"

namespace stepwise {

// Which states of the run are shown to `observe` (after the outcome's own
// bookkeeping): every `every`-th step, or exactly at `times` if not empty.
struct SolveOutput {
  std::uint64_t every = 1;
  std::vector<double> times;
  Observer observe;
};

// How far a run let a quantity drift that the exact solution keeps.
struct InvariantDrift {
  std::string name;
  double initial = 0.0, final = 0.0;
  double largest = 0.0;  // max |I(t) - I(0)| over the states shown and the last
};

struct SolveOutcome {
  std::string problem, description;
  const MethodEntry* method = nullptr;
  double T = 0.0;
  SolveResult result;
  std::vector<double> y;                    // the final state
  std::optional<ReferenceState> reference;  // exact or published, where known at T
  double max_error = 0.0;                   // max_i |y_i - y_ref,i|
  double significant_digits = 0.0;          // NaN without a reference
  std::size_t digits_components = 0;        // the first components they are taken over
  std::vector<std::string> component_names;
  std::vector<InvariantDrift> invariants;
  std::vector<std::string> warnings;
};

// Solves `problem` on [0, until (default its end time)] as `request` asks;
// UsageError before any step for a bad request.
SolveOutcome run_solve(const ReferenceProblem& problem, const MethodRequest& request,
                       std::optional<double> until = {}, const SolveOutput& output = {});

// A solve into the folder: trajectory.csv and invariants.csv written as the
// run goes, then final_state.csv and summary.json (not committed).
// `every` or `times` choose the rows as in SolveOutput; with neither given
// (every == 0) a fixed-step run writes every step, thinned to about 100 MB.
SolveOutcome solve_into(OutputFolder& folder, const ReferenceProblem& problem,
                        const MethodRequest& request, std::optional<double> until,
                        std::uint64_t every, const std::vector<double>& times);

// final_state.csv and summary.json into the folder (not committed).
void write_solve(const SolveOutcome& outcome, const MethodRequest& request, OutputFolder& folder);

// The statistics as (name, value) rows, in the order they are printed.
std::vector<std::pair<std::string, std::string>> statistics_rows(const SolveResult& result);

}  // namespace stepwise
