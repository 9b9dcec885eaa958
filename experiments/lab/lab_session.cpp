#include "lab_session.hpp"

#include <algorithm>
#include <cmath>

#include "integrators/own_methods.hpp"
#include "integrators/usage_error.hpp"
#include "systems/particles/scene_reader.hpp"
#include "systems/particles/scene_warnings.hpp"

namespace stepwise::lab {
namespace {

const std::vector<MethodEntry>& entries() {
  static const std::vector<MethodEntry> fixed_step = [] {
    std::vector<MethodEntry> kept;
    for (MethodEntry& entry : own_method_entries())
      if (entry.info.step_control == StepControl::fixed) kept.push_back(std::move(entry));
    return kept;
  }();
  return fixed_step;
}

const MethodEntry& entry_named(std::string_view name) {
  for (const MethodEntry& entry : entries())
    if (entry.info.name == name) return entry;
  std::string known;
  for (const MethodEntry& entry : entries()) known += (known.empty() ? "" : ", ") + entry.info.name;
  throw UsageError("the lab has no method '" + std::string(name) + "'; it has " + known);
}

}  // namespace

std::vector<const MethodInfo*> lab_methods() {
  std::vector<const MethodInfo*> infos;
  for (const MethodEntry& entry : entries()) infos.push_back(&entry.info);
  return infos;
}

const MethodInfo& lab_method(std::string_view name) { return entry_named(name).info; }

LabSession::LabSession(std::string_view scene_text, const std::string& file_name)
    : scene_(particles::read_scene_text(scene_text, file_name)),
      system_(particles::make_particle_system(scene_)),
      warnings_(particles::scene_warnings(scene_, *system_)),
      y0_(system_->dimension()) {
  system_->initial_state(y0_);
  for (const double v : y0_) y0_magnitude_ = std::max(y0_magnitude_, std::abs(v));
  // As simulate refuses it: beyond this the energies are not finite
  if (!(y0_magnitude_ <= system_->largest_finite_magnitude()))
    throw UsageError("the scene's coordinates (up to " + std::to_string(y0_magnitude_) +
                     ") are too large for its masses and stiffnesses: its energies would overflow");
}

double LabSession::scene_dt() const { return scene_.simulation.dt.value_or(1e-3); }

SolveOptions LabSession::options_for(double dt) const {
  SolveOptions options;  // as simulate's: dt and the scene's finite range
  options.dt = dt;
  options.largest_magnitude = system_->largest_finite_magnitude();
  return options;
}

void LabSession::start(const std::vector<std::string>& methods, double dt) {
  if (methods.empty() || methods.size() > max_lanes)
    throw UsageError("pick one to " + std::to_string(max_lanes) + " methods");
  if (!(dt > 0.0 && std::isfinite(dt))) throw UsageError("{dt} must be finite and > 0");
  std::vector<Lane> lanes;
  for (const std::string& name : methods) {
    Lane lane;
    lane.method = name;
    lane.integrator = entry_named(name).make();
    // What the method needs of the scene (a free particle for Verlet's
    // y = [x; v]) is refused now, as simulate refuses it, not at the first step
    check_request(lane.integrator->info(), *system_, 0.0, dt, options_for(dt));
    lane.y = y0_;
    lane.energy = system_->energy(lane.y);
    lanes.push_back(std::move(lane));
  }
  lanes_ = std::move(lanes);
  dt_ = dt;
}

void LabSession::advance(std::uint64_t steps) {
  if (steps == 0) return;
  SolveOptions options = options_for(dt_);
  options.max_steps = steps;
  for (Lane& lane : lanes_) {
    if (lane.status != SolveStatus::ok) continue;
    options.continues = SolveOptions::Continued{0.0, y0_magnitude_, lane.steps};
    // The grid point t_k = 0 + k dt, as one run from 0 computes it
    const double t_end = static_cast<double>(lane.steps + steps) * dt_;
    piece_start_ = lane.y;
    SolveResult result;
    try {
      result = lane.integrator->integrate(*system_, lane.t, t_end, lane.y, options);
    } catch (const std::exception& e) {  // start() checked the request: not expected
      result.status = SolveStatus::failed;
      result.message = e.what();
      result.t_reached = lane.t;
      lane.y = piece_start_;
    }
    lane.rhs_evals += result.statistics.rhs_evals;
    lane.status = result.status;
    lane.message = result.message;
    lane.t_ended = result.t_reached;
    if (result.status == SolveStatus::diverged) {
      lane.y = piece_start_;  // the blown-up state is not shown
    } else {
      lane.t = result.t_reached;  // a failed step leaves the state at its start
      lane.steps += result.step_reached;
    }
    lane.energy = system_->energy(lane.y);
  }
}

void LabSession::scene_state(std::size_t i, std::span<double> p_all,
                             std::span<double> v_all) const {
  system_->scene_state(lanes_.at(i).y, p_all, v_all);
}

}  // namespace stepwise::lab
