#include "solve_support.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

namespace stepwise {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok:
      return "ok";
    case SolveStatus::diverged:
      return "diverged";
    case SolveStatus::failed:
      return "failed";
  }
  return "unknown";
}

DivergenceGuard::DivergenceGuard(std::span<const double> y0, const SolveOptions& options) {
  double scale = 1.0;
  if (options.continues)
    scale = std::max(scale, options.continues->y0_magnitude);
  else
    for (double v : y0) scale = std::max(scale, std::abs(v));
  bound_ = std::min(options.divergence_factor * scale, options.largest_magnitude);
}

bool DivergenceGuard::diverged(std::span<const double> y) const {
  // NaN fails both comparisons; inf fails the first even when the bound is inf
  for (double v : y)
    if (!(std::abs(v) < std::numeric_limits<double>::infinity() && std::abs(v) <= bound_))
      return true;
  return false;
}

bool DivergenceGuard::diverged(const OdeSystem& system, std::span<const double> y) const {
  std::atomic<bool> any{false};
  system.for_each_part([&](std::size_t begin, std::size_t end) {
    if (diverged(y.subspan(begin, end - begin))) any.store(true, std::memory_order_relaxed);
  });
  return any.load(std::memory_order_relaxed);
}

SolveMeter::SolveMeter(const OdeSystem& system)
    : system_(system),
      start_counts_(system.counts()),
      start_time_(std::chrono::steady_clock::now()) {}

void SolveMeter::finish(SolveStatistics& statistics) const {
  const auto elapsed = std::chrono::steady_clock::now() - start_time_;
  statistics.wall_seconds = std::chrono::duration<double>(elapsed).count();
  statistics.rhs_evals = system_.counts().derivative - start_counts_.derivative;
  statistics.jacobian_evals = system_.counts().jacobian - start_counts_.jacobian;
}

std::string divergence_message(double t, std::uint64_t step, double bound) {
  std::ostringstream out;
  out.precision(6);
  out << "state diverged at t = " << t << " (step " << step
      << "): an entry became non-finite or exceeded |y| = " << bound;
  return out.str();
}

double relative_tolerance(const SolveOptions& options) { return options.rtol.value_or(1e-6); }
double absolute_tolerance(const SolveOptions& options) { return options.atol.value_or(1e-9); }

const char* to_string(StepControl control) {
  switch (control) {
    case StepControl::fixed:
      return "fixed";
    case StepControl::adaptive:
      return "adaptive";
    case StepControl::either:
      return "fixed|adaptive";
  }
  return "unknown";
}

StepControl check_request(const MethodInfo& method, const OdeSystem& system, double t0,
                          double t_end, const SolveOptions& options) {
  const std::string who = "method '" + method.name + "'";
  for (const auto& [key, value] : options.settings) {
    if (method.takes_setting(key)) continue;
    std::string message = who + " has no setting '" + key + "'";
    if (method.settings.empty()) {
      message += " (it takes none)";
    } else {
      message += "; its settings are";
      for (const std::string& known : method.settings) message += " " + known;
    }
    throw UnknownSetting(message, key, method.settings);
  }
  if (!(t_end > t0) || !std::isfinite(t_end) || !std::isfinite(t0))
    throw UsageError(who + ": the end time must be finite and after the start time");

  // How this run steps: by what the method takes and what the request gives
  const bool tolerances = options.rtol || options.atol;
  StepControl mode = method.step_control;
  switch (method.step_control) {
    case StepControl::fixed:
      if (tolerances) throw UsageError(who + " takes a fixed step: give {dt}, not {rtol}/{atol}");
      if (!options.dt) throw UsageError(who + " takes a fixed step: give {dt}");
      break;
    case StepControl::adaptive:
      if (options.dt) throw UsageError(who + " is adaptive: give {rtol}/{atol}, not {dt}");
      break;
    case StepControl::either:
      if (options.dt && tolerances)
        throw UsageError(who +
                         " takes a fixed step or tolerances: give {dt} or {rtol}/{atol}, "
                         "not both");
      if (!options.dt && !tolerances)
        throw UsageError(who + " takes a fixed step or tolerances: give {dt} or {rtol}/{atol}");
      mode = options.dt ? StepControl::fixed : StepControl::adaptive;
      break;
  }
  const auto require_positive = [&](const std::optional<double>& value, const char* name) {
    if (value && !(*value > 0.0 && std::isfinite(*value))) {
      std::ostringstream out;
      out << who << ": {" << name << "} must be finite and > 0, not " << *value;
      throw UsageError(out.str());
    }
  };
  require_positive(options.dt, "dt");
  require_positive(options.rtol, "rtol");
  require_positive(options.atol, "atol");
  // A run longer than max_steps would fail after all its work: refuse it now
  if (mode == StepControl::fixed &&
      (t_end - t0) / *options.dt > double(options.max_steps) * (1 + 1e-12) + 1) {
    std::ostringstream out;
    out << who << ": {dt} = " << *options.dt << " takes " << (t_end - t0) / *options.dt
        << " steps to the end time, more than the " << options.max_steps << " allowed";
    throw UsageError(out.str());
  }
  if (method.needs_jacobian && !system.has_jacobian())
    throw MissingCapability(who + " needs the system's Jacobian, and " + system.name() +
                            " has none");
  if (method.needs_second_order && system.second_order_size() == 0)
    throw MissingCapability(who + " needs a second-order system y = [x; v] with x' = v, and " +
                            system.name() + " is not of that form");
  if (options.continues) {
    if (!method.resumable)
      throw UsageError(who +
                       " cannot continue an earlier run (only the one-step methods of the "
                       "fixed-step driver can)");
    if (mode != StepControl::fixed)
      throw UsageError(who + ": only a fixed-step run can continue an earlier one");
    const double k = (t0 - options.continues->t_start) / *options.dt;
    if (!(k >= 0.0) || std::abs(k - std::round(k)) > 1e-9 * std::max(1.0, k))
      throw UsageError(who + ": a continued run must start on the earlier run's grid");
  }
  const std::vector<double>& times = options.output_times;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!(times[i] >= t0 && times[i] <= t_end))
      throw UsageError(who + ": output times must lie within [t0, t_end]");
    if (i > 0 && !(times[i] > times[i - 1])) throw UsageError(who + ": output times must increase");
  }
  return mode;
}

std::optional<std::string> setting(const SolveOptions& options, const char* key) {
  const auto found = options.settings.find(key);
  if (found == options.settings.end()) return std::nullopt;
  return found->second;
}

bool decimal_syntax(std::string_view text) {
  // [+-] digits [. digits] [e [+-] digits], or [+-] . digits ...: no hex, inf or nan
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i > start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  bool mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa = digits() || mantissa;
  }
  if (!mantissa) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == text.size();
}

std::optional<double> parse_number(const std::string& text) {
  if (!decimal_syntax(text)) return std::nullopt;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return value;
}

double positive_setting(const SolveOptions& options, const char* key, double fallback,
                        double below) {
  const auto text = setting(options, key);
  if (!text) return fallback;
  const auto value = parse_number(*text);
  if (value && *value > 0.0 && *value < below && std::isfinite(*value)) return *value;
  std::ostringstream range;
  if (std::isinf(below))
    range << "> 0";
  else
    range << "in (0, " << below << ")";
  throw UsageError(std::string(key) + " must be a number " + range.str() + ", not '" + *text + "'");
}

void check_dense_memory(const std::string& who, const SolveOptions& options, std::size_t n,
                        double matrices, const std::string& instead) {
  double limit = 2.0 * 1024 * 1024 * 1024;
  if (const auto text = setting(options, "memory_limit")) {
    std::string number = *text;
    double unit = 1.0;
    for (const auto& [suffix, bytes] : {std::pair<const char*, double>{"KiB", 1024.0},
                                        {"MiB", 1024.0 * 1024},
                                        {"GiB", 1024.0 * 1024 * 1024}})
      if (number.size() > 3 && number.ends_with(suffix)) {
        number.resize(number.size() - 3);
        unit = bytes;
      }
    const auto value = parse_number(number);
    if (!value || !(*value > 0.0) || !std::isfinite(*value))
      throw UsageError("memory_limit must be a size in bytes (or with KiB, MiB or GiB), not '" +
                       *text + "'");
    limit = *value * unit;
  }
  const double nn = static_cast<double>(n) * static_cast<double>(n);
  const double bytes = matrices * nn * sizeof(double);
  if (bytes <= limit) return;
  std::ostringstream out;
  out.precision(3);
  out << who << " would need about " << bytes / (1024.0 * 1024 * 1024)
      << " GiB for its dense matrices (" << matrices << " of " << n << " x " << n
      << " doubles), above the memory_limit of " << limit / (1024.0 * 1024 * 1024)
      << " GiB: " << instead << " (or raise the setting memory_limit)";
  throw UsageError(out.str());
}

}  // namespace stepwise
