// The lab's WebAssembly interface (embind): what lab.html calls.  Errors never
// cross as C++ exceptions: a call that can fail returns "" or the message,
// and a scene's location is kept for the page to point at.

#include <emscripten/bind.h>

#include <complex>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lab_session.hpp"
#include "shipped_scenes.hpp"
#include "systems/particles/scene_reader.hpp"

namespace stepwise::lab {
namespace {

using emscripten::val;

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> parts;
  std::istringstream in(list);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

template <class Numbers>
val float64_array(const Numbers& numbers) {
  val array = val::global("Float64Array").new_(numbers.size());
  for (std::size_t i = 0; i < numbers.size(); ++i) array.set(i, double(numbers[i]));
  return array;
}

// The page's handle on one scene and its runs.  Before a scene has loaded,
// or for a lane that is not there, the getters give empty values.
class Lab {
 public:
  // "" or the error; error_line()/error_column() locate a scene error (0 if none)
  std::string load(const std::string& text, const std::string& file_name) {
    error_line_ = error_column_ = 0;
    try {
      session_ = std::make_unique<LabSession>(text, file_name);
      return "";
    } catch (const particles::SceneError& e) {
      error_line_ = e.line();
      error_column_ = e.column();
      return e.what();
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  std::size_t error_line() const { return error_line_; }
  std::size_t error_column() const { return error_column_; }
  bool loaded() const { return session_ != nullptr; }

  std::string warnings() const {
    if (!session_) return "";
    std::string all;
    for (const std::string& w : session_->warnings()) all += w + "\n";
    return all;
  }
  double scene_dt() const { return session_ ? session_->scene_dt() : 1e-3; }
  int dimension() const { return session_ ? session_->scene().dimension : 2; }
  std::size_t particles() const { return session_ ? session_->scene().particles.size() : 0; }
  val radii() const {
    if (!session_) return float64_array(std::vector<double>{});
    std::vector<double> r;
    for (const auto& p : session_->scene().particles) r.push_back(p.radius);
    return float64_array(r);
  }
  val pinned() const {
    if (!session_) return float64_array(std::vector<double>{});
    std::vector<double> pinned;
    for (const auto& p : session_->scene().particles) pinned.push_back(p.pinned ? 1 : 0);
    return float64_array(pinned);
  }
  val springs() const {  // a, b, a, b, ...
    if (!session_) return float64_array(std::vector<double>{});
    std::vector<double> ab;
    for (const auto& s : session_->scene().springs) {
      ab.push_back(double(s.a));
      ab.push_back(double(s.b));
    }
    return float64_array(ab);
  }
  val walls() const {  // point (3), normal (3) per wall
    if (!session_) return float64_array(std::vector<double>{});
    std::vector<double> all;
    for (std::size_t i = 0; i < session_->scene().walls.size(); ++i) {
      const auto& wall = session_->scene().walls[i];
      for (int k = 0; k < 3; ++k) all.push_back(wall.point[k]);
      for (int k = 0; k < 3; ++k) all.push_back(wall.normal[k]);
    }
    return float64_array(all);
  }
  std::string effects() const {
    if (!session_) return "";
    std::string list;
    for (const std::string& e : session_->system().effects()) list += (list.empty() ? "" : ",") + e;
    return list;
  }

  // "" or the error
  std::string start(const std::string& methods, double dt) {
    if (!session_) return "no scene is loaded";
    try {
      session_->start(split(methods), dt);
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }
  void advance(double steps) {
    if (session_ && steps >= 1) session_->advance(static_cast<std::uint64_t>(steps));
  }
  double dt() const { return session_ ? session_->dt() : 0.0; }
  std::size_t lanes() const { return session_ ? session_->lane_count() : 0; }
  std::string method(std::size_t i) const { return lane(i).method; }
  double t(std::size_t i) const { return lane(i).t; }
  double steps(std::size_t i) const { return double(lane(i).steps); }
  double rhs_evals(std::size_t i) const { return double(lane(i).rhs_evals); }
  std::string status(std::size_t i) const { return to_string(lane(i).status); }
  std::string message(std::size_t i) const { return lane(i).message; }
  double t_ended(std::size_t i) const { return lane(i).t_ended; }
  // kinetic, gravity, spring, collision, total
  val energy(std::size_t i) const {
    const particles::Energy& E = lane(i).energy;
    return float64_array(
        std::vector<double>{E.kinetic, E.gravity, E.spring, E.collision, E.total()});
  }
  // Every particle's position (D per particle, scene order), then every velocity
  val state(std::size_t i) const {
    if (i >= lanes()) return float64_array(std::vector<double>{});
    const std::size_t n = std::size_t(dimension()) * particles();
    std::vector<double> pv(2 * n);
    session_->scene_state(i, std::span(pv).first(n), std::span(pv).subspan(n));
    return float64_array(pv);
  }

 private:
  const Lane& lane(std::size_t i) const {
    static const Lane none;
    return i < lanes() ? session_->lane(i) : none;
  }
  std::unique_ptr<LabSession> session_;
  std::size_t error_line_ = 0, error_column_ = 0;
};

std::string scene_names() {
  std::string list;
  for (const ShippedScene& s : shipped_scenes())
    list += (list.empty() ? "" : ",") + std::string(s.name);
  return list;
}

std::string scene_text(const std::string& name) {
  for (const ShippedScene& s : shipped_scenes())
    if (s.name == name) return std::string(s.text);
  return "";
}

bool known_method(const std::string& name) {
  for (const MethodInfo* info : lab_methods())
    if (info->name == name) return true;
  return false;
}

std::string method_names() {
  std::string list;
  for (const MethodInfo* info : lab_methods()) list += (list.empty() ? "" : ",") + info->name;
  return list;
}

// One line on the method, for the page's list
std::string method_description(const std::string& name) {
  if (!known_method(name)) return "";
  const MethodInfo& info = lab_method(name);
  return info.description + " (order " + std::to_string(info.order) +
         (info.implicit ? ", implicit" : ", explicit") + ")";
}

// R(z) at real z = lambda dt: the factor one step multiplies y by on
// y' = lambda y (negative: the sign flips each step).  NaN for a method
// without one (symplectic Euler and Verlet act on y = [x; v] only).
double amplification(const std::string& name, double z) {
  if (!known_method(name)) return std::numeric_limits<double>::quiet_NaN();
  const MethodInfo& info = lab_method(name);
  if (!info.stability_function) return std::numeric_limits<double>::quiet_NaN();
  return info.stability_function(std::complex<double>(z, 0.0)).real();
}

// Their limit on x'' = -omega^2 x: stable while omega dt is at most this (0 if unknown)
double oscillator_limit(const std::string& name) {
  return known_method(name) ? lab_method(name).oscillator_limit : 0.0;
}

}  // namespace
}  // namespace stepwise::lab

EMSCRIPTEN_BINDINGS(stepwise_lab) {
  using namespace stepwise::lab;
  emscripten::function("sceneNames", &scene_names);
  emscripten::function("sceneText", &scene_text);
  emscripten::function("methodNames", &method_names);
  emscripten::function("methodDescription", &method_description);
  emscripten::function("amplification", &amplification);
  emscripten::function("oscillatorLimit", &oscillator_limit);
  emscripten::class_<Lab>("Lab")
      .constructor<>()
      .function("load", &Lab::load)
      .function("errorLine", &Lab::error_line)
      .function("errorColumn", &Lab::error_column)
      .function("loaded", &Lab::loaded)
      .function("warnings", &Lab::warnings)
      .function("sceneDt", &Lab::scene_dt)
      .function("dimension", &Lab::dimension)
      .function("particles", &Lab::particles)
      .function("radii", &Lab::radii)
      .function("pinned", &Lab::pinned)
      .function("springs", &Lab::springs)
      .function("walls", &Lab::walls)
      .function("effects", &Lab::effects)
      .function("start", &Lab::start)
      .function("advance", &Lab::advance)
      .function("dt", &Lab::dt)
      .function("lanes", &Lab::lanes)
      .function("method", &Lab::method)
      .function("t", &Lab::t)
      .function("steps", &Lab::steps)
      .function("rhsEvals", &Lab::rhs_evals)
      .function("status", &Lab::status)
      .function("message", &Lab::message)
      .function("tEnded", &Lab::t_ended)
      .function("energy", &Lab::energy)
      .function("state", &Lab::state);
}
