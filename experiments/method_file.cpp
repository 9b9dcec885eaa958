#include "method_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <map>

#include "../integrators/tableau/formula_methods.hpp"
#include "../integrators/tableau/order_conditions.hpp"
#include "../systems/nearest_name.hpp"
#include "../systems/toml_file.hpp"
#include "data_paths.hpp"
#include "request.hpp"

namespace stepwise {
namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t max_method_file_bytes = 1u << 20;
constexpr std::size_t max_stages = 64, max_steps = 32;

class MethodFileReader : TomlFileReader<MethodFileError> {
 public:
  explicit MethodFileReader(std::string file) : TomlFileReader(std::move(file)) {}

  MethodEntry read(std::string_view text, std::vector<std::string>& warnings) {
    const toml::table root = parse(text);
    check_keys(root, {"name", "description", "source", "order", "runge_kutta", "multistep"}, "");
    const toml::node* name_node = root.get("name");
    if (!name_node) fail({1, 1}, "a method file needs name = \"...\"");
    const std::string name = text_of(*name_node, "name");
    if (name.empty() || name.find_first_of(" ,\t\"'") != std::string::npos)
      fail(name_node->source().begin, "'name' must be a word without spaces or commas");
    for (const MethodEntry& known : method_registry())
      if (known.info.name == name)
        fail(name_node->source().begin,
             "the name '" + name + "' is taken by another method; choose another");
    const std::string description =
        root.get("description") ? text_of(*root.get("description"), "description") : name;
    const std::string source =
        root.get("source") ? text_of(*root.get("source"), "source") : "method file " + file_;

    const toml::node* rk = root.get("runge_kutta");
    const toml::node* ms = root.get("multistep");
    if ((rk == nullptr) == (ms == nullptr))
      fail(name_node->source().begin,
           "a method file needs exactly one of [runge_kutta] and [multistep]");
    MethodFormula formula;
    if (rk) {
      formula.coefficients = runge_kutta(table_of(*rk, "runge_kutta"));
    } else {
      formula.coefficients = multistep(table_of(*ms, "multistep"), formula.start);
    }
    MethodEntry entry;
    try {
      entry = formula_method_entry(name, description, source, formula);
    } catch (const std::invalid_argument& e) {
      fail(start_at_, e.what());
    }
    if (const auto* table = std::get_if<ButcherTable>(&formula.coefficients)) {
      const RungeKuttaTheory theory = runge_kutta_theory(*table);
      for (const std::string& w : theory.warnings) warnings.push_back(file_ + ": " + w);
      check_claim(
          root, entry.info.order,
          [&]() -> std::string {
            for (const OrderCondition& c : theory.conditions)
              if (!c.satisfied) {
                const RootedTree& t = rooted_trees()[std::size_t(c.tree)];
                return "; the first that fails is " + t.condition + " = " + to_string(c.expected) +
                       " (tree " + t.bracket + ", order " + std::to_string(t.order) +
                       "), which is " + to_string(c.weight);
              }
            return "";
          },
          warnings);
    } else {
      check_claim(
          root, entry.info.order, [] { return std::string(); }, warnings);
    }
    return entry;
  }

 private:
  Coefficient number(const toml::node& node, const std::string& what) const {
    if (const auto* i = node.as_integer()) return rational_coefficient(std::to_string(i->get()));
    if (const auto* f = node.as_floating_point()) {
      if (!std::isfinite(f->get())) fail(node.source().begin, what + " must be finite");
      return float_coefficient(f->get());
    }
    if (const auto* s = node.as_string()) {
      try {
        return rational_coefficient(s->get());
      } catch (const std::invalid_argument& e) {
        fail(node.source().begin, what + ": " + e.what());
      }
    }
    fail(node.source().begin, what + " must be a number or a string holding a rational (\"2/3\")");
  }

  std::vector<Coefficient> vector(const toml::node& node, const std::string& what,
                                  std::size_t limit) const {
    const auto* array = node.as_array();
    if (!array) fail(node.source().begin, "'" + what + "' must be an array of numbers");
    if (array->empty()) fail(node.source().begin, "'" + what + "' must not be empty");
    if (array->size() > limit)
      fail(node.source().begin, "'" + what + "' has " + std::to_string(array->size()) +
                                    " entries, more than the limit of " + std::to_string(limit));
    std::vector<Coefficient> out;
    for (const toml::node& element : *array)
      out.push_back(number(element, "each entry of '" + what + "'"));
    return out;
  }

  const toml::node& required(const toml::table& t, const char* key, const char* section) const {
    const toml::node* node = t.get(key);
    if (!node) fail(t.source().begin, std::string("[") + section + "] needs '" + key + "'");
    return *node;
  }

  ButcherTable runge_kutta(const toml::table& t) {
    check_keys(t, {"A", "b", "c", "b_embedded"}, " in [runge_kutta]");
    ButcherTable table;
    table.b = vector(required(t, "b", "runge_kutta"), "b", max_stages);
    const std::size_t s = table.b.size();
    const toml::node& A = required(t, "A", "runge_kutta");
    const auto* rows = A.as_array();
    if (!rows) fail(A.source().begin, "'A' must be an array of rows");
    if (rows->size() != s)
      fail(A.source().begin, "'A' has " + std::to_string(rows->size()) + " rows, but b has " +
                                 std::to_string(s) + " weights: A must be " + std::to_string(s) +
                                 " x " + std::to_string(s));
    for (const toml::node& row : *rows) {
      table.A.push_back(vector(row, "A", max_stages));
      if (table.A.back().size() != s)
        fail(row.source().begin, "this row of A has " + std::to_string(table.A.back().size()) +
                                     " entries; A must be square, " + std::to_string(s) + " x " +
                                     std::to_string(s));
    }
    if (const toml::node* c = t.get("c")) {
      table.c = vector(*c, "c", max_stages);
      if (table.c.size() != s)
        fail(c->source().begin,
             "'c' has " + std::to_string(table.c.size()) + " entries, b has " + std::to_string(s));
    } else {
      table.c = row_sums(table.A);
    }
    if (const toml::node* e = t.get("b_embedded")) {
      table.b_embedded = vector(*e, "b_embedded", max_stages);
      if (table.b_embedded->size() != s)
        fail(e->source().begin, "'b_embedded' has " + std::to_string(table.b_embedded->size()) +
                                    " entries, b has " + std::to_string(s));
      if (!table.explicit_method())
        fail(e->source().begin, "an embedded pair is supported for explicit tables only");
    }
    start_at_ = t.source().begin;
    return table;
  }

  static std::vector<Coefficient> row_sums(const std::vector<std::vector<Coefficient>>& A) {
    std::vector<Coefficient> c;
    for (const auto& row : A) c.push_back(sum_of(row));
    return c;
  }

  MultistepFormula multistep(const toml::table& t, std::string& start) {
    check_keys(t, {"alpha", "beta", "start"}, " in [multistep]");
    MultistepFormula formula;
    const toml::node& alpha = required(t, "alpha", "multistep");
    formula.alpha = vector(alpha, "alpha", max_steps + 1);
    const toml::node& beta = required(t, "beta", "multistep");
    formula.beta = vector(beta, "beta", max_steps + 1);
    if (formula.alpha.size() < 2)
      fail(alpha.source().begin, "'alpha' needs k + 1 >= 2 entries (alpha_0 .. alpha_k)");
    if (formula.beta.size() != formula.alpha.size())
      fail(beta.source().begin, "'beta' has " + std::to_string(formula.beta.size()) +
                                    " entries, alpha has " + std::to_string(formula.alpha.size()) +
                                    ": both need k + 1");
    if (formula.alpha.back().value == 0.0)
      fail(alpha.as_array()->back().source().begin,
           "alpha_k, the last entry of 'alpha', must not be 0");
    const toml::node* start_node = t.get("start");
    start_at_ = start_node ? start_node->source().begin : t.source().begin;
    start = start_node ? text_of(*start_node, "start") : "rk4";
    if (formula.steps() > 1) {
      try {
        start = method_by_name(start).info.name;
      } catch (const std::invalid_argument& e) {
        fail(start_at_, std::string("start method: ") + e.what());
      }
    }
    return formula;
  }

  template <class FirstFailure>
  void check_claim(const toml::table& root, int order, FirstFailure first_failure,
                   std::vector<std::string>& warnings) const {
    const toml::node* claim = root.get("order");
    if (!claim) return;
    const auto* value = claim->as_integer();
    if (!value || value->get() < 0 || value->get() > 100)
      fail(claim->source().begin, "'order' must be a whole number from 0 to 100");
    if (value->get() == order) return;
    warnings.push_back(file_ + ":" + std::to_string(claim->source().begin.line) + ":" +
                       std::to_string(claim->source().begin.column) + ": the file claims order " +
                       std::to_string(value->get()) + ", the order conditions give " +
                       std::to_string(order) +
                       (value->get() > order ? first_failure() : std::string()));
  }

  toml::source_position start_at_{1, 1};
};

// Files read so far, by canonical path: the name they registered
std::map<fs::path, std::string>& loaded() {
  static std::map<fs::path, std::string> files;
  return files;
}

}  // namespace

bool names_method_file(const std::string& name) {
  if (name.rfind("table:", 0) == 0) return true;
  std::error_code error;
  return name.size() > 5 && name.ends_with(".toml") && fs::is_regular_file(name, error);
}

std::vector<std::string> shelf_method_names() {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& file : fs::directory_iterator(method_directory(), error))
    if (file.path().extension() == ".toml") names.push_back(file.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

const MethodEntry& method_from_file(const std::string& spelled,
                                    std::vector<std::string>* warnings) {
  fs::path path = spelled;
  if (spelled.rfind("table:", 0) == 0) {
    const std::string shelf_name = spelled.substr(6);
    path = method_directory() / (shelf_name + ".toml");
    std::error_code error;
    if (shelf_name.find('/') != std::string::npos || !fs::is_regular_file(path, error)) {
      const std::vector<std::string> known = shelf_method_names();
      std::string message = "no method file '" + shelf_name + "' in " + method_directory().string();
      if (const std::string near = nearest_name(shelf_name, known); !near.empty())
        message += " (did you mean 'table:" + near + "'?)";
      throw UsageError(message);
    }
  }
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  if (const auto it = loaded().find(canonical); it != loaded().end()) {
    register_alias(spelled, it->second);
    return find_method(it->second);
  }
  std::vector<std::string> found;
  MethodEntry entry = MethodFileReader(path.string())
                          .read(TomlFileReader<MethodFileError>::read_file(
                                    path, max_method_file_bytes, "method file"),
                                found);
  const std::string name = entry.info.name;
  register_method(std::move(entry));
  loaded()[canonical] = name;
  register_alias(spelled, name);
  if (warnings) warnings->insert(warnings->end(), found.begin(), found.end());
  return find_method(name);
}

}  // namespace stepwise
