#include "formula_methods.hpp"

#include <memory>
#include <stdexcept>

#include "../fixed_step_method.hpp"
#include "../implicit_method.hpp"
#include "exact_number.hpp"
#include "multistep_theory.hpp"
#include "order_conditions.hpp"
#include "runge_kutta_methods.hpp"
#include "stability_polynomial.hpp"

namespace stepwise {
namespace {

MethodEntry runge_kutta_entry(MethodInfo info, const ButcherTable& table) {
  const RungeKuttaTheory theory = runge_kutta_theory(table);
  const StabilityFunction R = stability_function(table);
  info.order = theory.order;
  info.stability_function = R;
  info.evaluations_per_step = int(table.stages());
  if (table.explicit_method()) {
    info.family = "Runge-Kutta (explicit table)";
    if (table.b_embedded && theory.embedded_order) {
      info.family = "Runge-Kutta (embedded pair table)";
      info.step_control = StepControl::either;
      const int lower = std::min(theory.order, *theory.embedded_order);
      info.step_note =
          "one evaluation per stage and attempt; with dt, the weights b at fixed steps";
      return {info, [info, table, lower] {
                return tableau::make_embedded_table_method(info, table, lower);
              }};
    }
    return {info, [info, table] { return tableau::make_explicit_table_method(info, table); }};
  }
  info.implicit = true;
  info.needs_jacobian = true;
  info.evaluations_per_step = 0;
  if (table.diagonally_implicit()) {
    info.family = "Runge-Kutta (diagonally implicit table)";
    info.step_note = "Newton for each implicit stage, one Jacobian and factorization each";
    return {info, [info, table] { return tableau::make_diagonally_implicit_method(info, table); }};
  }
  info.family = "Runge-Kutta (fully implicit table)";
  info.settings = {"linear_solver", "memory_limit", "newton_rtol", "newton_atol"};
  info.step_note =
      "simplified Newton on all stages: one Jacobian and one LU of I - h A (x) J a step";
  return {info, [info, table] { return tableau::make_fully_implicit_method(info, table); }};
}

MethodEntry multistep_entry(MethodInfo info, const MultistepFormula& formula,
                            const std::string& start) {
  const MultistepTheory theory = multistep_theory(formula);
  info.order = theory.order;
  info.family = formula.explicit_method() ? "multistep (explicit)" : "multistep (implicit)";
  info.step_note = "after the first " + std::to_string(formula.steps() - 1) + " steps by " + start +
                   " (and after any change of step), one evaluation a step" +
                   (formula.explicit_method() ? "" : " plus Newton's");
  // The growth per step on y' = lambda y: the dominant root of rho - z sigma
  info.stability_function = [formula](std::complex<double> z) { return dominant_root(formula, z); };
  if (!formula.explicit_method()) {
    info.implicit = true;
    info.needs_jacobian = true;
    info.settings = implicit_stage_settings(true);
  } else {
    info.evaluations_per_step = 1;
  }
  const MethodEntry& starter = find_method(start);
  if (!starter.info.takes_dt() || starter.info.needs_second_order)
    throw std::invalid_argument("start method '" + start +
                                "' must take a fixed step dt on any first-order system");
  if (starter.info.implicit && !info.implicit)
    throw std::invalid_argument(
        "start method '" + start +
        "' is implicit: an explicit multistep method needs an explicit start");
  // The start method's settings are the multistep method's too
  for (const std::string& s : starter.info.settings)
    if (!info.takes_setting(s)) info.settings.push_back(s);
  return {info,
          [info, formula, start] { return tableau::make_multistep_method(info, formula, start); }};
}

}  // namespace

MethodEntry formula_method_entry(const std::string& name, const std::string& description,
                                 const std::string& source, MethodFormula formula) {
  MethodInfo info{.name = name, .source = source, .description = description};
  auto shared = std::make_shared<const MethodFormula>(formula);
  info.formula = shared;
  if (const auto* table = std::get_if<ButcherTable>(&formula.coefficients))
    return runge_kutta_entry(std::move(info), *table);
  return multistep_entry(std::move(info), std::get<MultistepFormula>(formula.coefficients),
                         formula.start);
}

std::optional<int> theoretical_order(const MethodInfo& info) {
  if (!info.formula) return std::nullopt;
  if (const auto* table = std::get_if<ButcherTable>(&info.formula->coefficients))
    return runge_kutta_theory(*table).order;
  return multistep_theory(std::get<MultistepFormula>(info.formula->coefficients)).order;
}

std::size_t formula_steps(const MethodInfo& info) {
  if (!info.formula) return 1;
  const auto* formula = std::get_if<MultistepFormula>(&info.formula->coefficients);
  return formula ? std::max<std::size_t>(1, formula->steps()) : 1;
}

ButcherTable rational_table(const std::vector<std::vector<const char*>>& A,
                            const std::vector<const char*>& b,
                            const std::vector<const char*>& b_embedded) {
  ButcherTable table;
  for (const auto& row : A) {
    table.A.emplace_back();
    tableau::Number sum(0);
    for (const char* x : row) {
      table.A.back().push_back(rational_coefficient(x));
      sum += tableau::Number::from(table.A.back().back());
    }
    table.A.back().resize(b.size(), Coefficient{0.0, "0"});
    table.c.push_back(sum.coefficient());
  }
  for (const char* x : b) table.b.push_back(rational_coefficient(x));
  if (!b_embedded.empty()) {
    table.b_embedded.emplace();
    for (const char* x : b_embedded) table.b_embedded->push_back(rational_coefficient(x));
  }
  return table;
}

}  // namespace stepwise
