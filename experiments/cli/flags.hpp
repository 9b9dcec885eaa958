#pragma once
// What every subcommand of the command line shares: exit statuses, lists
// and NAME=VALUE assignments as typed, and the library's errors spelled with
// flag names ({dt_min} as --dt-min).

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace stepwise {

class ReferenceProblem;

// 0: done; 1: the run failed (a solver error); 2: bad input (arguments,
// scene, output folder), nothing written.
enum ExitCode : int { exit_ok = 0, exit_failure = 1, exit_usage = 2 };

// "a, b,c" -> {"a", "b", "c"}: items trimmed of spaces, empty ones dropped.
std::vector<std::string> split_list(const std::string& list);
// A method argument as the registry knows it: a method file ("x.toml",
// "table:NAME") is read and registered, and its warnings printed on stderr.
std::string method_name(const std::string& spelled);
// split_list, each through method_name.
std::vector<std::string> method_list(const std::string& list);

// --param NAME=VALUE..., each value a number.
std::map<std::string, double> parameter_assignments(const std::vector<std::string>& assignments);
// The problem --problem names, its --param assignments set; an ODE file's
// notes and warnings go to stderr.
std::unique_ptr<ReferenceProblem> problem_named(const std::string& name,
                                                const std::vector<std::string>& assignments);
// --setting KEY=VALUE...
std::map<std::string, std::string> setting_assignments(const std::vector<std::string>& assignments);

// A check for count options (CLI11's ->check): "" if `text` is a whole number
// >= 1, else what is wrong; an unsigned option would otherwise take -3 as 2^64 - 3.
std::string whole_number_at_least_one(const std::string& text);

// Checks for every number option (CLI11's ->check), which would otherwise
// read 0x10 as 16: "" if `text` is a decimal number (or whole number), else what is wrong.
std::string decimal_number(const std::string& text);
std::string decimal_integer(const std::string& text);

// The flag of a library parameter: dt_min -> --dt-min.
std::string flag_of(std::string_view parameter);

// What convergence and work-precision run on: a reference problem with its
// parameters (--problem, --param) or a particle scene (--scene), one of the two.
struct SubjectFlags {
  std::string problem, scene;
  std::vector<std::string> parameters;
};
void add_subject_options(CLI::App& command, SubjectFlags& subject);
// UsageError unless exactly one of --problem and --scene is given.
void require_one_subject(const SubjectFlags& subject);

}  // namespace stepwise
