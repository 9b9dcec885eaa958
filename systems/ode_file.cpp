#include "ode_file.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "difference_jacobian.hpp"
#include "nearest_name.hpp"
#include "toml_file.hpp"

namespace stepwise {
namespace {

constexpr std::uintmax_t max_ode_file_bytes = 1u << 20;
constexpr std::size_t max_variables = 1000;  // the dense Jacobian has n^2 entries

double pow_function(double base, double exponent) { return std::pow(base, exponent); }

bool is_identifier(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// x in 6 significant digits; NaN of either sign as "nan"
std::string format(double x) {
  if (std::isnan(x)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// The expression for a message: whole up to 60 characters, else the 60
// around `column`, with "..." where it is cut.
std::string excerpt(const std::string& text, std::size_t column) {
  if (text.size() <= 60) return text;
  const std::size_t from = column > 30 ? std::min(column - 30, text.size() - 60) : 0;
  return (from > 0 ? "..." : "") + text.substr(from, 60) + (from + 60 < text.size() ? "..." : "");
}

// One compiled expression and where its text is in the file.
struct Expression {
  std::unique_ptr<mu::Parser> parser;
  std::string text;
  toml::source_region at;
  double operator()() const { return parser->Eval(); }
};

// Which names an expression may use.
enum class Scope { parameters, time_and_parameters, everything };

class OdeFileProblem final : public ReferenceProblem {
 public:
  std::string name() const override { return name_; }
  std::string description() const override { return description_; }
  std::size_t dimension() const override { return variables_.size(); }
  bool has_jacobian() const override { return true; }
  double default_end_time() const override { return until_; }
  void initial_state(std::span<double> y0) const override {
    for (std::size_t i = 0; i < y0.size(); ++i) y0[i] = initial_[i]();
  }
  bool has_exact_solution() const override { return !exact_.empty(); }
  void exact_solution(double t, std::span<double> y) const override {
    *time_ = t;
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = exact_[i]();
  }
  std::vector<std::string> component_names() const override { return variables_; }
  std::vector<std::string> invariant_names() const override { return invariant_names_; }
  void invariants(double t, std::span<const double> y, std::span<double> values) const override {
    set_state(t, y);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = invariants_[i]();
  }

 protected:
  void evaluate_derivative(double t, std::span<const double> y,
                           std::span<double> dydt) const override {
    set_state(t, y);
    for (std::size_t i = 0; i < dydt.size(); ++i) dydt[i] = equations_[i]();
  }

  void evaluate_jacobian(double t, std::span<const double> y, std::span<double> J) const override {
    if (!jacobian_.empty()) {
      std::fill(J.begin(), J.end(), 0.0);
      set_state(t, y);
      for (const auto& [entry, expression] : jacobian_) J[entry] = expression();
      return;
    }
    difference_(*this, t, y, J);
  }

  void check_parameters() const override {
    std::vector<double> y0(dimension()), f(dimension());
    initial_state(y0);
    evaluate_derivative(0.0, y0, f);
    for (std::size_t i = 0; i < y0.size(); ++i) {
      if (!std::isfinite(y0[i]))
        throw std::invalid_argument(name_ + ": the initial value of " + variables_[i] + " is " +
                                    format(y0[i]) + " with these parameters");
      if (!std::isfinite(f[i]))
        throw std::invalid_argument(name_ + ": " + variables_[i] + "' = " + equations_[i].text +
                                    " is not finite at t = 0 with these parameters");
    }
  }

 private:
  friend class OdeFileReader;

  void set_state(double t, std::span<const double> y) const {
    *time_ = t;
    std::copy(y.begin(), y.end(), state_);
  }

  std::string name_, description_;
  std::vector<std::string> variables_, invariant_names_;
  double until_ = 0.0;
  // The values the expressions read, at fixed addresses: t, the state, the parameters
  std::unique_ptr<double[]> symbols_;
  double* time_ = nullptr;
  double* state_ = nullptr;
  std::vector<Expression> initial_, equations_, exact_, invariants_;
  std::vector<std::pair<std::size_t, Expression>> jacobian_;  // (i n + j, d f_i / d y_j)
  mutable DifferenceJacobian difference_{0};
};

class OdeFileReader : TomlFileReader<OdeFileError> {
 public:
  OdeFileReader(std::string file, std::vector<std::string>& notes)
      : TomlFileReader(std::move(file)), notes_(notes) {}

  std::unique_ptr<ReferenceProblem> read(std::string_view text) {
    const toml::table root = parse(text);
    check_keys(root,
               {"name", "description", "source", "variables", "until", "parameters", "initial",
                "equations", "exact", "jacobian", "invariants"},
               "");
    auto problem = std::make_unique<OdeFileProblem>();
    problem_ = problem.get();
    const toml::node& name_node = required(root, "name", "an ODE file");
    problem->name_ = text_of(name_node, "name");
    if (!is_identifier_with_dashes(problem->name_))
      fail(name_node.source().begin,
           "'name' must be a word of letters, digits, '-' and '_', starting with a letter");
    problem->description_ = root.get("description")
                                ? text_of(*root.get("description"), "description")
                                : "the ODE of " + file_;
    if (const toml::node* source = root.get("source")) text_of(*source, "source");
    read_until(required(root, "until", "an ODE file"));
    read_variables(required(root, "variables", "an ODE file"));
    read_parameters(root.get("parameters"));
    problem->symbols_ = std::make_unique<double[]>(1 + variables_.size() + parameters_.size());
    problem->time_ = &problem->symbols_[0];
    problem->state_ = &problem->symbols_[1];
    for (std::size_t k = 0; k < parameters_.size(); ++k) {
      double* slot = &problem->symbols_[1 + variables_.size() + k];
      *slot = parameter_values_[k];
      problem->declare(parameters_[k], slot, "", "a parameter of " + file_);
    }
    const std::size_t n = variables_.size();
    problem->initial_ =
        per_variable(required(root, "initial", "an ODE file"), "initial", Scope::parameters, true);
    problem->equations_ = per_variable(required(root, "equations", "an ODE file"), "equations",
                                       Scope::everything, false);
    if (const toml::node* exact = root.get("exact"))
      problem->exact_ = per_variable(*exact, "exact", Scope::time_and_parameters, false);
    if (const toml::node* jacobian = root.get("jacobian")) read_jacobian(*jacobian);
    if (const toml::node* invariants = root.get("invariants")) read_invariants(*invariants);
    problem->difference_ = DifferenceJacobian(n);

    check_at_start();
    if (problem->jacobian_.empty())
      notes_.push_back(file_ +
                       ": no [jacobian]: implicit methods use forward differences, step h_j = "
                       "sqrt(eps) max(|y_j|, 1) = 1.5e-8 max(|y_j|, 1), " +
                       std::to_string(n + 1) +
                       " derivative evaluations per Jacobian (counted); each entry is off by "
                       "about h_j |d2f/dy_j2| / 2 + 2 eps |f| / h_j, some 1e-8 relative");
    return problem;
  }

 private:
  static bool is_identifier_with_dashes(const std::string& name) {
    std::string underscored = name;
    std::replace(underscored.begin(), underscored.end(), '-', '_');
    return is_identifier(underscored);
  }

  const toml::node& required(const toml::table& t, const char* key, const char* what) const {
    const toml::node* node = t.get(key);
    if (!node) fail(t.source().begin, std::string(what) + " needs '" + key + "'");
    return *node;
  }

  double number(const toml::node& node, const std::string& what) const {
    double value = 0.0;
    if (const auto* i = node.as_integer())
      value = double(i->get());
    else if (const auto* f = node.as_floating_point())
      value = f->get();
    else
      fail(node.source().begin, what + " must be a number");
    if (!std::isfinite(value) || std::abs(value) > 1e100)
      fail(node.source().begin, what + " must be a finite number within 1e100");
    return value;
  }

  // A number, or a string holding an expression of numbers ("8/3").
  double constant(const toml::node& node, const std::string& what) const {
    if (!node.is_string()) return number(node, what);
    const std::string text = node.as_string()->get();
    double value = 0.0;
    try {
      mu::Parser parser;
      parser.SetExpr(text);
      value = parser.Eval();
    } catch (const mu::Parser::exception_type& error) {
      const std::size_t column = std::min<std::size_t>(error.GetPos(), text.size());
      fail(inside(node, column), what + ", column " + std::to_string(column + 1) + " of \"" +
                                     excerpt(text, column) + "\": " + error.GetMsg() +
                                     " (a parameter is a number)");
    }
    if (!std::isfinite(value) || std::abs(value) > 1e100)
      fail(node.source().begin, what + " = " + text + " must be a finite number within 1e100");
    return value;
  }

  void read_until(const toml::node& node) {
    problem_->until_ = number(node, "'until'");
    if (problem_->until_ <= 0.0)
      fail(node.source().begin, "'until', the default end time, must be positive");
  }

  void claim_name(const std::string& name, const toml::source_position& at, const char* what) {
    if (!is_identifier(name))
      fail(at, std::string(what) + " '" + name +
                   "' must be a name of letters, digits and '_', starting with a letter");
    if (name == "t") fail(at, "'t' is the time; a " + std::string(what) + " needs another name");
    if (functions_.count(name))
      fail(at, "'" + name + "' is a function of the expressions; a " + std::string(what) +
                   " needs another name");
    if (std::find(variables_.begin(), variables_.end(), name) != variables_.end() ||
        std::find(parameters_.begin(), parameters_.end(), name) != parameters_.end())
      fail(at, "the name '" + name + "' is used twice (each variable and parameter needs its own)");
  }

  void read_variables(const toml::node& node) {
    const auto* array = node.as_array();
    if (!array || array->empty())
      fail(node.source().begin, "'variables' must be a non-empty array of names, [\"x\", \"y\"]");
    if (array->size() > max_variables)
      fail(node.source().begin, "'variables' has " + std::to_string(array->size()) +
                                    " names, more than the limit of " +
                                    std::to_string(max_variables));
    for (const toml::node& element : *array) {
      const std::string v = text_of(element, "each entry of variables");
      claim_name(v, element.source().begin, "variable");
      variables_.push_back(v);
    }
    problem_->variables_ = variables_;
  }

  void read_parameters(const toml::node* node) {
    if (!node) return;
    for (const auto& [key, value] : table_of(*node, "parameters")) {
      const std::string p(key.str());
      claim_name(p, key.source().begin, "parameter");
      parameters_.push_back(p);
      parameter_values_.push_back(constant(value, "parameter '" + p + "'"));
    }
  }

  std::vector<std::string> names_in(Scope scope) const {
    std::vector<std::string> names = parameters_;
    if (scope != Scope::parameters) names.push_back("t");
    if (scope == Scope::everything) names.insert(names.end(), variables_.begin(), variables_.end());
    return names;
  }

  // The position of character `index` of a string node's text, where the
  // string is written on one line without escapes (else its start).
  static toml::source_position inside(const toml::node& node, std::size_t index) {
    toml::source_position at = node.source().begin;
    const auto* s = node.as_string();
    if (s && node.source().end.line == at.line &&
        node.source().end.column == at.column + s->get().size() + 2)
      at.column += toml::source_index(1 + index);
    return at;
  }

  Expression compile(const toml::node& node, const std::string& what, Scope scope) {
    return compile_text(text_of(node, what), node, what, scope);
  }

  // A number as an expression, exactly: %.17g reads back as the same double.
  Expression number_or_expression(const toml::node& node, const std::string& what, Scope scope) {
    if (node.is_string()) return compile(node, what, scope);
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", number(node, what));
    return compile_text(text, node, what, scope);
  }

  Expression compile_text(std::string text, const toml::node& node, const std::string& what,
                          Scope scope) {
    Expression e;
    e.text = std::move(text);
    e.at = node.source();
    for (std::size_t i = 0; i < e.text.size(); ++i)
      if (static_cast<unsigned char>(e.text[i]) < 0x20)
        fail(inside(node, i),
             what + ", column " + std::to_string(i + 1) + ": a control character in an expression");
    e.parser = std::make_unique<mu::Parser>();
    mu::Parser& p = *e.parser;
    try {
      p.DefineFun("pow", pow_function);
      if (scope != Scope::parameters) p.DefineVar("t", problem_->time_);
      if (scope == Scope::everything)
        for (std::size_t i = 0; i < variables_.size(); ++i)
          p.DefineVar(variables_[i], &problem_->state_[i]);
      for (std::size_t k = 0; k < parameters_.size(); ++k)
        p.DefineVar(parameters_[k], &problem_->symbols_[1 + variables_.size() + k]);
      p.SetExpr(e.text);
      p.Eval();  // muparser compiles on the first evaluation
    } catch (const mu::Parser::exception_type& error) {
      const std::size_t column = std::min<std::size_t>(error.GetPos(), e.text.size());
      const std::string token = error.GetToken();
      std::string message;
      if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN && is_identifier(token)) {
        message = "unknown name '" + token + "'";
        std::vector<std::string> known = names_in(scope);
        known.insert(known.end(), functions_.begin(), functions_.end());
        // (any one letter is one edit from another: no guess for those)
        if (const std::string near = nearest_name(token, known); !near.empty() && token.size() > 1)
          message += " (did you mean '" + near + "'?)";
        if (scope == Scope::parameters) message += "; an initial value may use the parameters only";
        if (scope == Scope::time_and_parameters)
          message += "; an exact solution may use t and the parameters only";
      } else {
        message = error.GetMsg();
      }
      fail(inside(node, column), what + ", column " + std::to_string(column + 1) + " of \"" +
                                     excerpt(e.text, column) + "\": " + message);
    }
    if (p.GetNumResults() != 1)
      fail(node.source().begin, what + ": one expression, without ',' between parts");
    return e;
  }

  // One expression for each variable, in the order of `variables`.
  std::vector<Expression> per_variable(const toml::node& node, const std::string& section,
                                       Scope scope, bool numbers_allowed) {
    const toml::table& table = table_of(node, section);
    for (const auto& [key, value] : table) {
      const std::string k(key.str());
      if (std::find(variables_.begin(), variables_.end(), k) != variables_.end()) continue;
      std::string message = "'" + k + "' in [" + section + "] is not a variable";
      if (const std::string near = nearest_name(k, variables_); !near.empty())
        message += " (did you mean '" + near + "'?)";
      fail(key.source().begin, message + "; the variables are " + joined(variables_));
    }
    std::vector<Expression> expressions;
    for (const std::string& v : variables_) {
      const toml::node* entry = table.get(v);
      if (!entry)
        fail(table.source().begin, "the variable '" + v + "' has no entry in [" + section + "]");
      const std::string what = "[" + section + "] " + v;
      if (numbers_allowed)
        expressions.push_back(number_or_expression(*entry, what, scope));
      else if (entry->is_string())
        expressions.push_back(compile(*entry, what, scope));
      else
        fail(entry->source().begin, what + " must be a string holding an expression, \"...\"");
    }
    return expressions;
  }

  void read_jacobian(const toml::node& node) {
    const std::size_t n = variables_.size();
    for (const auto& [key, value] : table_of(node, "jacobian")) {
      const std::string k(key.str());
      const std::size_t slash = k.find('/');
      const auto index_of = [&](std::string part) -> std::optional<std::size_t> {
        if (part.size() < 2 || part[0] != 'd') return std::nullopt;
        part.erase(0, 1);
        const auto it = std::find(variables_.begin(), variables_.end(), part);
        if (it == variables_.end()) return std::nullopt;
        return std::size_t(it - variables_.begin());
      };
      const auto row = slash == std::string::npos ? std::nullopt : index_of(k.substr(0, slash));
      const auto col = slash == std::string::npos ? std::nullopt : index_of(k.substr(slash + 1));
      if (!row || !col)
        fail(key.source().begin, "a [jacobian] entry is named \"d<variable>/d<variable>\" (\"d" +
                                     variables_[0] + "/d" + variables_.back() + "\"), not \"" + k +
                                     "\"; the variables are " + joined(variables_));
      if (!value.is_string())
        fail(value.source().begin, "[jacobian] " + k + " must be a string holding an expression");
      problem_->jacobian_.emplace_back(*row * n + *col,
                                       compile(value, "[jacobian] " + k, Scope::everything));
    }
  }

  void read_invariants(const toml::node& node) {
    for (const auto& [key, value] : table_of(node, "invariants")) {
      const std::string k(key.str());
      if (!value.is_string())
        fail(value.source().begin, "[invariants] " + k + " must be a string holding an expression");
      problem_->invariant_names_.push_back(k);
      problem_->invariants_.push_back(compile(value, "[invariants] " + k, Scope::everything));
    }
  }

  // What must hold at t = 0: finite values; and what should (the exact
  // solution starts at the initial values and solves the equations, the
  // Jacobian is the equations' derivative).
  void check_at_start() {
    OdeFileProblem& p = *problem_;
    const std::size_t n = variables_.size();
    std::vector<double> y0(n), f(n);
    p.initial_state(y0);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(y0[i]))
        fail(p.initial_[i].at.begin,
             "the initial value of " + variables_[i] + " is " + format(y0[i]));
    p.evaluate_derivative(0.0, y0, f);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(f[i]))
        fail(p.equations_[i].at.begin,
             variables_[i] + "' = " + p.equations_[i].text + " is " + format(f[i]) + " at t = 0");
    for (std::size_t i = 0; i < p.invariants_.size(); ++i) {
      std::vector<double> values(p.invariants_.size());
      p.invariants(0.0, y0, values);
      if (!std::isfinite(values[i]))
        fail(p.invariants_[i].at.begin,
             "the invariant " + p.invariant_names_[i] + " is " + format(values[i]) + " at t = 0");
    }
    if (!p.exact_.empty()) check_exact(y0);
    if (!p.jacobian_.empty()) check_jacobian(y0, f);
  }

  void check_exact(const std::vector<double>& y0) {
    OdeFileProblem& p = *problem_;
    const std::size_t n = variables_.size();
    std::vector<double> y(n), f(n), before(n), after(n);
    p.exact_solution(0.0, y);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(y[i]))
        fail(p.exact_[i].at.begin,
             "the exact " + variables_[i] + " is " + format(y[i]) + " at t = 0");
      if (std::abs(y[i] - y0[i]) > 1e-12 * std::max(1.0, std::abs(y0[i])))
        notes_.push_back(located(p.exact_[i].at.begin) + ": warning: the exact " + variables_[i] +
                         " at t = 0 is " + format(y[i]) + ", the initial value " + format(y0[i]) +
                         ": errors are measured against a solution from another start");
    }
    // d/dt of the exact solution by central differences, against the equations
    for (const double t : {p.until_ / 3, 2 * p.until_ / 3}) {
      const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, t);
      p.exact_solution(t - h, before);
      p.exact_solution(t + h, after);
      p.exact_solution(t, y);
      p.evaluate_derivative(t, y, f);
      for (std::size_t i = 0; i < n; ++i) {
        const double slope = (after[i] - before[i]) / (2 * h);
        if (std::isfinite(slope) && std::isfinite(f[i]) &&
            std::abs(slope - f[i]) <= 1e-5 * std::max({1.0, std::abs(f[i]), std::abs(y[i])}))
          continue;
        notes_.push_back(located(p.exact_[i].at.begin) +
                         ": warning: [exact] does not solve "
                         "[equations]: at t = " +
                         format(t) + " the exact " + variables_[i] + " changes at " +
                         format(slope) +
                         " (central differences), its equation "
                         "gives " +
                         format(f[i]));
        return;
      }
    }
  }

  void check_jacobian(const std::vector<double>& y0, const std::vector<double>& f0) {
    OdeFileProblem& p = *problem_;
    const std::size_t n = variables_.size();
    std::vector<double> analytic(n * n), y = y0, f(n);
    p.evaluate_jacobian(0.0, y0, analytic);
    for (std::size_t j = 0; j < n; ++j) {
      // central differences, error O(h^2)
      const double h =
          std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(y0[j]));
      std::vector<double> plus(n), minus(n);
      y[j] = y0[j] + h;
      p.evaluate_derivative(0.0, y, plus);
      y[j] = y0[j] - h;
      p.evaluate_derivative(0.0, y, minus);
      y[j] = y0[j];
      for (std::size_t i = 0; i < n; ++i) {
        const double difference = (plus[i] - minus[i]) / (2 * h);
        const double a = analytic[i * n + j];
        const double scale = std::max({1.0, std::abs(a), std::abs(difference), std::abs(f0[i])});
        if (std::abs(a - difference) <= 1e-5 * scale) continue;
        const std::string entry = "d" + variables_[i] + "/d" + variables_[j];
        const auto given = std::find_if(p.jacobian_.begin(), p.jacobian_.end(),
                                        [&](const auto& e) { return e.first == i * n + j; });
        const std::string where =
            given != p.jacobian_.end() ? located(given->second.at.begin) : file_;
        notes_.push_back(where + ": warning: [jacobian] " + entry + " is " + format(a) +
                         (given == p.jacobian_.end() ? " (not given)" : "") +
                         " at t = 0, the "
                         "equations' central differences give " +
                         format(difference) +
                         ": Newton's method will converge slowly or not at all");
        return;
      }
    }
  }

  static std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  std::vector<std::string>& notes_;
  OdeFileProblem* problem_ = nullptr;
  std::vector<std::string> variables_, parameters_;
  std::vector<double> parameter_values_;
  const std::set<std::string> functions_ = {
      "sin",  "cos",   "tan",   "asin",  "acos", "atan", "atan2", "sinh", "cosh",
      "tanh", "asinh", "acosh", "atanh", "exp",  "log",  "ln",    "log2", "log10",
      "sqrt", "pow",   "abs",   "min",   "max",  "sign", "rint",  "sum",  "avg"};
};

}  // namespace

std::unique_ptr<ReferenceProblem> read_ode_text(std::string_view text, const std::string& file,
                                                std::vector<std::string>& notes) {
  return OdeFileReader(file, notes).read(text);
}

std::unique_ptr<ReferenceProblem> read_ode_file(const std::filesystem::path& path,
                                                std::vector<std::string>& notes) {
  return read_ode_text(
      TomlFileReader<OdeFileError>::read_file(path, max_ode_file_bytes, "ODE file"), path.string(),
      notes);
}

}  // namespace stepwise
