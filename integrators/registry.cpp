#include "registry.hpp"

#include <map>

#include "own_methods.hpp"
#include "reference/reference_methods.hpp"
#include "tableau/builtin_formulas.hpp"

namespace stepwise {
namespace {

std::deque<MethodEntry> build_registry() {
  std::deque<MethodEntry> entries;
  for (MethodEntry& entry : own_method_entries()) entries.push_back(std::move(entry));
  for (MethodEntry& entry : reference_methods()) entries.push_back(std::move(entry));
  for (MethodEntry& entry : entries)
    if (!entry.info.formula) entry.info.formula = builtin_formula(entry.info.name);
  return entries;
}

std::deque<MethodEntry>& registry() {
  static std::deque<MethodEntry> entries = build_registry();
  return entries;
}

std::map<std::string, std::string, std::less<>>& aliases() {
  static std::map<std::string, std::string, std::less<>> spelled;
  return spelled;
}

}  // namespace

UnknownMethod::UnknownMethod(std::string name, std::vector<std::string> known)
    : std::invalid_argument("unknown method '" + name + "'"),
      name_(std::move(name)),
      known_(std::move(known)) {}

const std::deque<MethodEntry>& method_registry() { return registry(); }

void register_method(MethodEntry entry) {
  const std::string& name = entry.info.name;
  if (name.empty()) throw std::invalid_argument("a method to register needs a name");
  if (!entry.make) throw std::invalid_argument("method '" + name + "' needs a factory (make)");
  for (const MethodEntry& known : registry())
    if (known.info.name == name)
      throw std::invalid_argument("a method named '" + name + "' is already registered");
  registry().push_back(std::move(entry));
}

void register_alias(std::string alias, std::string name) {
  find_method(name);
  aliases()[std::move(alias)] = std::move(name);
}

const MethodEntry& find_method(std::string_view name) {
  for (const MethodEntry& entry : method_registry())
    if (entry.info.name == name) return entry;
  if (const auto it = aliases().find(name); it != aliases().end()) return find_method(it->second);
  throw UnknownMethod(std::string(name), method_names());
}

std::unique_ptr<Integrator> make_method(std::string_view name) { return find_method(name).make(); }

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const MethodEntry& entry : method_registry()) names.push_back(entry.info.name);
  return names;
}

}  // namespace stepwise
