#include "flags.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "experiments/method_file.hpp"
#include "experiments/request.hpp"
#include "integrators/solve_support.hpp"
#include "integrators/usage_error.hpp"

namespace stepwise {
namespace {

// "KEY=VALUE" split at the first '='; UsageError naming the flag otherwise
std::pair<std::string, std::string> assignment(const std::string& text, const char* flag,
                                               const char* form) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw UsageError(std::string(flag) + " takes " + form + ", not '" + text + "'");
  return {text.substr(0, equals), text.substr(equals + 1)};
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    if (const std::string name = trimmed(item); !name.empty()) items.push_back(name);
  return items;
}

std::string method_name(const std::string& spelled) {
  if (!names_method_file(spelled)) return spelled;
  std::vector<std::string> warnings;
  const std::string name = method_from_file(spelled, &warnings).info.name;
  for (const std::string& warning : warnings) std::cerr << "stepwise: warning: " << warning << "\n";
  return name;
}

std::vector<std::string> method_list(const std::string& list) {
  std::vector<std::string> names = split_list(list);
  for (std::string& name : names) name = method_name(name);
  return names;
}

std::unique_ptr<ReferenceProblem> problem_named(const std::string& name,
                                                const std::vector<std::string>& assignments) {
  std::vector<std::string> notes;
  auto problem = problem_by_name(name, parameter_assignments(assignments), &notes);
  for (const std::string& note : notes)
    std::cerr << "stepwise: " << (note.find(": warning: ") == std::string::npos ? "note: " : "")
              << note << "\n";
  return problem;
}

std::map<std::string, double> parameter_assignments(const std::vector<std::string>& assignments) {
  std::map<std::string, double> parameters;
  for (const std::string& text : assignments) {
    const auto [key, value] = assignment(text, "--param", "NAME=VALUE");
    const std::optional<double> number = parse_number(value);
    if (!number) throw UsageError("--param " + key + ": '" + value + "' is not a number");
    parameters[key] = *number;
  }
  return parameters;
}

std::map<std::string, std::string> setting_assignments(
    const std::vector<std::string>& assignments) {
  std::map<std::string, std::string> settings;
  for (const std::string& text : assignments) {
    const auto [key, value] = assignment(text, "--setting", "KEY=VALUE");
    settings[key] = value;
  }
  return settings;
}

std::string whole_number_at_least_one(const std::string& text) {
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || text.find_first_not_of('0') == std::string::npos)
    return "must be a whole number >= 1, not '" + text + "'";
  // Above 2^64 - 1 it would be read as the largest count, not as typed
  const std::string significant = text.substr(text.find_first_not_of('0'));
  if (significant.size() > 20 || (significant.size() == 20 && significant > "18446744073709551615"))
    return "must be at most 18446744073709551615, not '" + text + "'";
  return "";
}

std::string decimal_number(const std::string& text) {
  return decimal_syntax(text) ? "" : "must be a decimal number, not '" + text + "'";
}

std::string decimal_integer(const std::string& text) {
  const std::size_t start = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  const bool digits =
      text.size() > start && text.find_first_not_of("0123456789", start) == std::string::npos;
  return digits ? "" : "must be a whole decimal number, not '" + text + "'";
}

void add_subject_options(CLI::App& command, SubjectFlags& subject) {
  CLI::Option* problem = command.add_option("--problem", subject.problem,
                                            "Reference problem (see 'stepwise problems')");
  command
      .add_option("--scene", subject.scene,
                  "Or a particle scene, against a high-accuracy reference solve")
      ->excludes(problem);
  command.add_option("--param", subject.parameters, "Problem parameter NAME=VALUE (repeatable)");
}

void require_one_subject(const SubjectFlags& subject) {
  if (subject.problem.empty() == subject.scene.empty())
    throw UsageError("give either --problem or --scene");
}

std::string flag_of(std::string_view parameter) {
  std::string flag = "--";
  for (const char c : parameter) flag += c == '_' ? '-' : c;
  return flag;
}

}  // namespace stepwise
