#pragma once
// A particle system assembled from a scene: only the effects the scene calls
// for take part in the derivative.  State y = [positions; velocities] of the
// free particles (pinned ones are not in the state), D = 2 or 3 components each:
//   p_a' = v_a,  m_a v_a' = f_a = f^g_a + f^s_a + f^d_a + f^c_a
// (gravity, springs, dampers, collisions; see gravity.hpp, spring.hpp,
// damper.hpp, collision.hpp for each formula).

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "../../integrators/ode_system.hpp"
#include "scene.hpp"

namespace stepwise::particles {

// Energies of a state (J).  Pinned particles contribute nothing (their
// energies are constants), nor do springs between two pinned particles.
struct Energy {
  double kinetic = 0.0;    // sum (1/2) m_a |v_a|^2
  double gravity = 0.0;    // sum -m_a g . p_a
  double spring = 0.0;     // sum (1/2) k (L - l_ab)^2
  double collision = 0.0;  // sum (1/2) k_c z^2 over contacts (z < 0)
  double total() const { return kinetic + gravity + spring + collision; }
};

// How the collision effect finds its contacts.
enum class ContactSearch { grid, brute_force };  // grid: broad_phase.hpp's HierarchicalGrid

struct ParticleSystemOptions {
  ContactSearch contact_search = ContactSearch::grid;
  // Threads for the derivative's gravity and spring loops and the springs'
  // Jacobian blocks (not in a scene with collisions, whose contact search
  // runs on one thread), and for the rows of the Jacobian's assembly and of
  // the implicit methods' Krylov and multigrid products
  // (OdeSystem::for_each_range); 0: the machine's cores.  Scenes below
  // parallel_minimum free particles run on one thread: on a 32 x 32 cloth
  // (1022) an evaluation takes some 25 us; two threads made it 1.27x faster
  // alone, and rk4 on it no faster (stiff_scale_benchmark).  Any count gives
  // the same bits: each particle adds its springs' forces in the order of
  // one thread (a spring between two threads' blocks is computed by both),
  // and each Jacobian entry and each row of a product is summed in the
  // order of one thread.
  unsigned threads = 0;
  static constexpr std::size_t parallel_minimum = 2048;
  static constexpr unsigned max_threads = 256;  // more is refused (UsageError)
};

class ParticleSystem : public OdeSystem {
 public:
  int space_dimension() const { return space_dimension_; }        // D
  std::size_t particle_count() const { return particle_count_; }  // pinned included
  std::size_t free_particle_count() const { return free_count_; }
  std::size_t dimension() const final { return 2 * space_dimension_ * free_count_; }
  std::size_t second_order_size() const final { return space_dimension_ * free_count_; }
  std::size_t position_block_size() const final {
    return static_cast<std::size_t>(space_dimension_);
  }
  bool has_sparse_jacobian() const final { return true; }
  // Without the compressed springs' and contacts' stiffness across their
  // direction and the dampers' position gains (effects.hpp)
  bool has_definite_jacobian() const final { return true; }

  // The effects that take part in the derivative, in the order they run.
  virtual const std::vector<std::string>& effects() const = 0;

  // y0 from the scene's positions and velocities of the free particles.
  virtual void initial_state(std::span<double> y0) const = 0;
  // Positions and velocities of every scene particle (pinned included, in
  // scene order), D x particle_count() each, column-major, from the state y.
  virtual void scene_state(std::span<const double> y, std::span<double> p_all,
                           std::span<double> v_all) const = 0;

  virtual Energy energy(std::span<const double> y) const = 0;
  // The energy the scene has to exchange at state y (J): the sum of the
  // magnitudes of its energies, |kinetic| + |gravity| + |spring| + |collision|,
  // plus the work gravity does on the free mass M over the size of the scene,
  // M |g| L (L the diagonal of the box holding every particle).  A run's
  // energy gain is judged against it: a scene at rest at the origin has zero
  // energies, yet falls.
  virtual double energy_scale(std::span<const double> y) const = 0;
  // The magnitude of state entries up to which the energies and forces stay
  // finite: with |x|, |v| <= B every energy is at most C (3B)^2, C = M (1 + |g|)
  // + 4 sum k + sum c + 4 k_c n_colliders + 1, so B = 1e150 / (3 sqrt(C)).
  // A run beyond it is diverged (SolveOptions::largest_magnitude), so no
  // frame ever holds an infinite energy.
  double largest_finite_magnitude() const { return largest_finite_magnitude_; }
  // The threads the system's loops run on: 1 below parallel_minimum free
  // particles.  A scene with collisions evaluates its derivative on one
  // thread and shares only the implicit methods' products (for_each_range).
  virtual unsigned threads() const = 0;
  // Linear momentum sum m_a v_a of the free particles (kg m/s; third entry 0 in 2D).
  virtual Eigen::Vector3d momentum(std::span<const double> y) const = 0;

 protected:
  ParticleSystem(int space_dimension, std::size_t particle_count, std::size_t free_count)
      : space_dimension_(space_dimension),
        particle_count_(particle_count),
        free_count_(free_count) {}
  double largest_finite_magnitude_ = 0.0;  // set by the derived system

 private:
  int space_dimension_;
  std::size_t particle_count_;
  std::size_t free_count_;
};

// Checks the scene (check_scene) and builds its system.
std::unique_ptr<ParticleSystem> make_particle_system(const Scene& scene,
                                                     const ParticleSystemOptions& options = {});

}  // namespace stepwise::particles
