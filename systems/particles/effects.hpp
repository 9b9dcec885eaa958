#pragma once
// The effects a particle system is assembled from, one class per effect: each
// adds its forces f_a, its Jacobian blocks df_a/dp_b and df_a/dv_b, and its
// potential energy.  The system runs only the effects its scene asks for, so an
// absent effect costs nothing.  Indices here are free-particle indices (columns
// of the state views); a pinned partner enters as a fixed anchor position.

#include <cstdint>
#include <string>
#include <vector>

#include "broad_phase.hpp"
#include "collision.hpp"
#include "damper.hpp"
#include "gravity.hpp"
#include "particle_system.hpp"
#include "spring.hpp"
#include "thread_team.hpp"

namespace stepwise::particles {

// The blocks df_a/dq_b (q = p or v) of the force Jacobian, D x D each: where
// each goes, and its values row by row.  The system scales row a by 1/m_a and
// adds the rows of p' = v.  A block costs its D^2 values and one place (80
// bytes in 3D, where scalar triplets took 216), and a Jacobian of springs,
// which keeps its places from step to step, is compared with the last one
// by its places alone (8 bytes a block).
template <int D>
class JacobianBlocks {
 public:
  // Block (row, column): the force on free particle `row`, against state block
  // `column` (the position of particle b is block b, its velocity block
  // free_count + b)
  struct Place {
    std::uint32_t row, column;
    bool operator==(const Place&) const = default;
  };

  void clear() {
    places_.clear();
    values_.clear();
  }
  const std::vector<Place>& places() const { return places_; }
  // D^2 values per place, row-major
  const std::vector<double>& values() const { return values_; }

  // df_a/dq_b += G; q is the velocity (else the position) of b.
  void add(std::size_t a, std::size_t b, bool velocity, const Mat<D>& G) {
    places_.push_back({static_cast<std::uint32_t>(a),
                       static_cast<std::uint32_t>((velocity ? free_count_ : 0) + b)});
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) values_.push_back(G(i, j));
  }
  // A pair force (f_b = -f_a) whose f_a depends on q_b - q_a, with G = df_a/dq_b:
  //   df_a/dq_b = G, df_a/dq_a = -G, df_b/dq_a = G, df_b/dq_b = -G.
  void add_pair(std::size_t a, std::size_t b, bool velocity, const Mat<D>& G) {
    add(a, b, velocity, G);
    add(a, a, velocity, -G);
    add(b, a, velocity, G);
    add(b, b, velocity, -G);
  }
  // A force on a from a pinned partner, G = df_a/dq_partner: only df_a/dq_a = -G remains.
  void add_anchored(std::size_t a, bool velocity, const Mat<D>& G) { add(a, a, velocity, -G); }

  // The free particles: where the velocity blocks start
  void set_free_count(std::size_t free_count) { free_count_ = free_count; }
  // The definite form (OdeSystem::definite_sparse_jacobian): the same
  // places, without the terms that make the velocity system indefinite
  void set_definite(bool definite) { definite_ = definite; }
  bool definite() const { return definite_; }

 private:
  std::vector<Place> places_;
  std::vector<double> values_;
  bool definite_ = false;
  std::size_t free_count_ = 0;
};

template <int D>
class Effect {
 public:
  virtual ~Effect() = default;
  // The names this effect reports in a run's summary.
  virtual std::vector<std::string> names() const = 0;
  // f += this effect's forces (f: D x n free particles)
  virtual void add_forces(ConstPointsView<D> x, ConstPointsView<D> v, PointsView<D> f) const = 0;
  // f = this effect's forces: the first effect of a system sets f, saving a pass over zeros
  virtual void set_forces(ConstPointsView<D> x, ConstPointsView<D> v, PointsView<D> f) const {
    f.setZero();
    add_forces(x, v, f);
  }
  virtual void add_jacobian(ConstPointsView<D> x, ConstPointsView<D> v,
                            JacobianBlocks<D>& J) const = 0;
  virtual void add_energy(ConstPointsView<D> x, Energy& energy) const = 0;
};

// f_a = m_a g on every free particle.
template <int D>
class GravityEffect final : public Effect<D> {
 public:
  // team: the system's threads, or null for one
  GravityEffect(std::vector<double> m, const Vec<D>& g, ThreadTeam* team)
      : m_(std::move(m)), g_(g), team_(team) {}
  std::vector<std::string> names() const override { return {"gravity"}; }
  void add_forces(ConstPointsView<D>, ConstPointsView<D>, PointsView<D> f) const override {
    over_particles([&](std::size_t a) { f.col(a) += gravity_force<D>(m_[a], g_); });
  }
  void set_forces(ConstPointsView<D>, ConstPointsView<D>, PointsView<D> f) const override {
    over_particles([&](std::size_t a) { f.col(a) = gravity_force<D>(m_[a], g_); });
  }
  void add_jacobian(ConstPointsView<D>, ConstPointsView<D>, JacobianBlocks<D>&) const override {
  }  // constant force
  void add_energy(ConstPointsView<D> x, Energy& energy) const override {
    for (std::size_t a = 0; a < m_.size(); ++a)
      energy.gravity += gravity_energy<D>(m_[a], g_, x.col(a));
  }

 private:
  template <class PerParticle>
  void over_particles(const PerParticle& body) const {
    const auto range = [&](std::size_t begin, std::size_t end) {
      for (std::size_t a = begin; a < end; ++a) body(a);
    };
    if (team_)
      team_->run(m_.size(), range);
    else
      range(0, m_.size());
  }

  std::vector<double> m_;  // kg, per free particle
  Vec<D> g_;               // m/s^2
  ThreadTeam* team_;
};

// Springs, and with Damped their dampers, packed: springs between two free
// particles, and springs from a free particle to a pinned anchor.
template <int D, bool Damped>
class SpringEffect final : public Effect<D> {
 public:
  struct PairSpring {
    std::uint32_t a, b;
    double k, l_ab, c;
  };
  struct AnchoredSpring {
    Vec<D> anchor;  // the pinned partner's position
    std::uint32_t a;
    double k, l_ab, c;
  };

  // team: the system's threads (free_count particles), or null for one
  SpringEffect(std::vector<PairSpring> pairs, std::vector<AnchoredSpring> anchored,
               std::size_t free_count, ThreadTeam* team)
      : pairs_(std::move(pairs)), anchored_(std::move(anchored)), team_(team) {
    if (team_) index_incidence(free_count);
  }

  std::vector<std::string> names() const override {
    if (Damped) return {"springs", "dampers"};
    return {"springs"};
  }

  void add_forces(ConstPointsView<D> x_view, ConstPointsView<D> v_view,
                  PointsView<D> f_view) const override {
    // Local copies of the views: Eigen's vector stores may alias anything the
    // caller can reach, which would reload the views' pointers every spring
    const ConstPointsView<D> x = x_view, v = v_view;
    PointsView<D> f = f_view;
    if (team_) {
      add_forces_by_particle(x, v, f);
      return;
    }
    for (const PairSpring& s : pairs_) {
      if constexpr (Damped)
        add_damped_spring<D>(s.a, s.b, s.k, s.l_ab, s.c, x, v, f);
      else
        add_spring<D>(s.a, s.b, s.k, s.l_ab, x, f);
    }
    for (const AnchoredSpring& s : anchored_) f.col(s.a) += anchored_force(s, x, v);
  }

  void add_jacobian(ConstPointsView<D> x, ConstPointsView<D> v,
                    JacobianBlocks<D>& J) const override {
    // The definite form drops the dampers' position gains: they are not
    // symmetric (Baraff & Witkin 1998, section 5.2)
    const bool definite = J.definite();
    for (const PairSpring& s : pairs_) {
      const Separation<D> sep = separation<D>(x.col(s.a), x.col(s.b));
      Mat<D> K = spring_stiffness<D>(sep, s.k, s.l_ab, definite);
      if constexpr (Damped) {
        if (!definite) K += damper_position_gain<D>(sep, v.col(s.a), v.col(s.b), s.c);
        J.add_pair(s.a, s.b, true, damper_velocity_gain<D>(sep, s.c));
      }
      J.add_pair(s.a, s.b, false, K);
    }
    for (const AnchoredSpring& s : anchored_) {
      const Separation<D> sep = separation<D>(x.col(s.a), s.anchor);
      Mat<D> K = spring_stiffness<D>(sep, s.k, s.l_ab, definite);
      if constexpr (Damped) {
        if (!definite) K += damper_position_gain<D>(sep, v.col(s.a), Vec<D>::Zero(), s.c);
        J.add_anchored(s.a, true, damper_velocity_gain<D>(sep, s.c));
      }
      J.add_anchored(s.a, false, K);
    }
  }

  void add_energy(ConstPointsView<D> x, Energy& energy) const override {
    for (const PairSpring& s : pairs_)
      energy.spring += spring_energy((x.col(s.b) - x.col(s.a)).norm(), s.k, s.l_ab);
    for (const AnchoredSpring& s : anchored_)
      energy.spring += spring_energy((s.anchor - x.col(s.a)).norm(), s.k, s.l_ab);
  }

 private:
  static Vec<D> pair_force(const PairSpring& s, const ConstPointsView<D>& x,
                           const ConstPointsView<D>& v) {
    const Separation<D> sep = separation<D>(x.col(s.a), x.col(s.b));
    if constexpr (Damped)
      return damped_spring_force<D>(sep, v.col(s.a), v.col(s.b), s.k, s.l_ab, s.c);
    else
      return spring_force<D>(sep, s.k, s.l_ab);
  }
  static Vec<D> anchored_force(const AnchoredSpring& s, const ConstPointsView<D>& x,
                               const ConstPointsView<D>& v) {
    const Separation<D> sep = separation<D>(x.col(s.a), s.anchor);
    if constexpr (Damped)
      return damped_spring_force<D>(sep, v.col(s.a), Vec<D>::Zero(), s.k, s.l_ab, s.c);
    else
      return spring_force<D>(sep, s.k, s.l_ab);
  }

  // For each particle, its pair springs in index order (2 s, or 2 s + 1 where
  // it is b, which takes -f_a), then its anchored springs in index order: the
  // order in which the one-thread loop above adds to it.  And the springs
  // each particle owns (it is their a), whose f_a the thread of that
  // particle computes: its sums then read mostly forces of its own.
  void index_incidence(std::size_t free_count) {
    const auto count_into = [&](std::vector<std::uint32_t>& start, auto&& particles_of) {
      start.assign(free_count + 1, 0);
      particles_of([&](std::uint32_t p, std::uint32_t) { ++start[p + 1]; });
      for (std::size_t p = 0; p < free_count; ++p) start[p + 1] += start[p];
    };
    const auto fill = [&](const std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& of,
                          auto&& particles_of) {
      of.resize(start.back());
      std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
      particles_of([&](std::uint32_t p, std::uint32_t entry) { of[next[p]++] = entry; });
    };
    const auto pair_ends = [&](auto&& add) {
      for (std::uint32_t s = 0; s < pairs_.size(); ++s)
        add(pairs_[s].a, 2 * s), add(pairs_[s].b, 2 * s + 1);
    };
    const auto owners = [&](auto&& add) {
      for (std::uint32_t s = 0; s < pairs_.size(); ++s) add(pairs_[s].a, s);
    };
    const auto anchors = [&](auto&& add) {
      for (std::uint32_t s = 0; s < anchored_.size(); ++s) add(anchored_[s].a, s);
    };
    count_into(pair_start_, pair_ends);
    fill(pair_start_, pair_of_, pair_ends);
    count_into(owned_start_, owners);
    fill(owned_start_, owned_, owners);
    count_into(anchored_start_, anchors);
    fill(anchored_start_, anchored_of_, anchors);
    pair_forces_.resize(D, static_cast<Eigen::Index>(pairs_.size()));
  }

  // The same sums on the team: each pair spring's f_a once, by its a's
  // thread, then each particle's sum in its one-thread order
  void add_forces_by_particle(const ConstPointsView<D>& x, const ConstPointsView<D>& v,
                              PointsView<D>& f) const {
    const std::size_t particles = pair_start_.size() - 1;
    team_->run(particles, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = owned_start_[begin]; k < owned_start_[end]; ++k)
        pair_forces_.col(owned_[k]) = pair_force(pairs_[owned_[k]], x, v);
    });
    team_->run(particles, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        Vec<D> f_p = f.col(p);
        for (std::size_t k = pair_start_[p]; k < pair_start_[p + 1]; ++k) {
          const std::uint32_t e = pair_of_[k];
          if (e & 1u)
            f_p -= pair_forces_.col(e >> 1);
          else
            f_p += pair_forces_.col(e >> 1);
        }
        for (std::size_t k = anchored_start_[p]; k < anchored_start_[p + 1]; ++k)
          f_p += anchored_force(anchored_[anchored_of_[k]], x, v);
        f.col(p) = f_p;
      }
    });
  }

  std::vector<PairSpring> pairs_;
  std::vector<AnchoredSpring> anchored_;
  ThreadTeam* team_;
  // With a team: the incidence above and the pair forces f_a, D x pairs
  std::vector<std::uint32_t> pair_start_, pair_of_, owned_start_, owned_, anchored_start_,
      anchored_of_;
  mutable Eigen::Matrix<double, D, Eigen::Dynamic> pair_forces_;
};

// Penalty collisions between spheres (radius > 0) and with walls.  The
// colliders are gathered into one packed array each evaluation, free ones
// first, then pinned ones; the broad phase finds the candidate pairs.
template <int D>
class CollisionEffect final : public Effect<D> {
 public:
  struct Wall {
    Vec<D> q, n;
  };

  CollisionEffect(double k_c, std::vector<std::uint32_t> free_index, std::vector<double> r,
                  Eigen::Matrix<double, D, Eigen::Dynamic> pinned_p, std::vector<Wall> walls,
                  ContactSearch search)
      : k_c_(k_c),
        free_index_(std::move(free_index)),
        r_(std::move(r)),
        walls_(std::move(walls)),
        search_(search),
        grid_(r_) {
    const Eigen::Index n_free = static_cast<Eigen::Index>(free_index_.size());
    p_.resize(D, n_free + pinned_p.cols());
    p_.rightCols(pinned_p.cols()) = pinned_p;
    f_.resize(D, p_.cols());
    for (const double r : r_) h_ = std::max(h_, 2.0 * r);
  }

  std::vector<std::string> names() const override { return {"collisions"}; }

  void add_forces(ConstPointsView<D> x, ConstPointsView<D>, PointsView<D> f) const override {
    gather(x);
    f_.setZero();
    for_each_contact([&](std::size_t i, std::size_t j, const Separation<D>& sep, double z) {
      const Vec<D> f_a = contact_force<D>(sep, z, k_c_);
      f_.col(i) += f_a;
      f_.col(j) -= f_a;
    });
    for (std::size_t i = 0; i < free_index_.size(); ++i) {
      Vec<D> f_i = f_.col(i);
      for (const Wall& w : walls_) {
        const double z = wall_penetration<D>(p_.col(i), r_[i], w.q, w.n);
        f_i += wall_force<D>(z, w.n, k_c_);
      }
      f.col(free_index_[i]) += f_i;
    }
  }

  void add_jacobian(ConstPointsView<D> x, ConstPointsView<D>, JacobianBlocks<D>& J) const override {
    gather(x);
    const std::size_t n_free = free_index_.size();
    for_each_contact([&](std::size_t i, std::size_t j, const Separation<D>& sep, double) {
      const Mat<D> K = spring_stiffness<D>(sep, k_c_, r_[i] + r_[j], J.definite());
      if (j < n_free)  // both free (i < j)
        J.add_pair(free_index_[i], free_index_[j], false, K);
      else if (i < n_free)
        J.add_anchored(free_index_[i], false, K);
    });
    for (std::size_t i = 0; i < n_free; ++i)
      for (const Wall& w : walls_)
        if (wall_penetration<D>(p_.col(i), r_[i], w.q, w.n) < 0.0)
          J.add(free_index_[i], free_index_[i], false, wall_stiffness<D>(w.n, k_c_));
  }

  void add_energy(ConstPointsView<D> x, Energy& energy) const override {
    gather(x);
    const std::size_t n_free = free_index_.size();
    for_each_contact([&](std::size_t i, std::size_t, const Separation<D>&, double z) {
      if (i < n_free) energy.collision += 0.5 * k_c_ * z * z;
    });
    for (std::size_t i = 0; i < n_free; ++i)
      for (const Wall& w : walls_) {
        const double z = wall_penetration<D>(p_.col(i), r_[i], w.q, w.n);
        if (z < 0.0) energy.collision += 0.5 * k_c_ * z * z;
      }
  }

 private:
  // Copy the free colliders' positions into the packed array
  void gather(ConstPointsView<D> x) const {
    for (std::size_t i = 0; i < free_index_.size(); ++i) p_.col(i) = x.col(free_index_[i]);
  }

  // visit(i, j, separation, z) for every pair of colliders in contact (z < 0)
  template <class Visit>
  void for_each_contact(Visit&& visit) const {
    if (h_ == 0.0) return;  // no collider has a radius
    auto test = [&](std::size_t i, std::size_t j) {
      const Separation<D> sep = separation<D>(p_.col(i), p_.col(j));
      const double z = penetration(sep.L, r_[i], r_[j]);
      if (z < 0.0) visit(i, j, sep, z);
    };
    if (search_ == ContactSearch::grid)
      grid_.for_each_candidate_pair(p_, test);
    else
      for_each_pair_brute_force<D>(p_, test);
  }

  double k_c_;
  std::vector<std::uint32_t> free_index_;  // collider i < n_free -> free particle
  std::vector<double> r_;                  // radius per collider
  std::vector<Wall> walls_;
  ContactSearch search_;
  double h_ = 0.0;  // 2 r_max: zero when no collider has a radius
  mutable Eigen::Matrix<double, D, Eigen::Dynamic> p_, f_;
  mutable HierarchicalGrid<D> grid_;
};

}  // namespace stepwise::particles
