#pragma once
// The effects a particle system is assembled from, one class per effect: each
// adds its forces f_a, its Jacobian blocks df_a/dp_b and df_a/dv_b, and its
// potential energy.  The system runs only the effects its scene asks for, so an
// absent effect costs nothing.  Indices here are free-particle indices (columns
// of the state views); a pinned partner enters as a fixed anchor position.

#include <algorithm>
#include <cassert>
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
    set(extend(1), a, b, velocity, G);
  }
  // A pair force (f_b = -f_a) whose f_a depends on q_b - q_a, with G = df_a/dq_b:
  //   df_a/dq_b = G, df_a/dq_a = -G, df_b/dq_a = G, df_b/dq_b = -G.
  void add_pair(std::size_t a, std::size_t b, bool velocity, const Mat<D>& G) {
    set_pair(extend(4), a, b, velocity, G);
  }
  // Room for `count` more blocks, for set and set_pair: the first one's index.
  // Blocks written by index on several threads, each at its own, keep the
  // order that adding them one by one gives.
  std::size_t extend(std::size_t count) {
    const std::size_t first = places_.size();
    places_.resize(first + count);
    values_.resize((first + count) * D * D);
    return first;
  }
  // Block k is df_a/dq_b = G (as add)
  void set(std::size_t k, std::size_t a, std::size_t b, bool velocity, const Mat<D>& G) {
    places_[k] = {static_cast<std::uint32_t>(a),
                  static_cast<std::uint32_t>((velocity ? free_count_ : 0) + b)};
    double* value = values_.data() + k * D * D;
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) value[D * i + j] = G(i, j);
  }
  // Blocks k to k + 3 are add_pair's four
  void set_pair(std::size_t k, std::size_t a, std::size_t b, bool velocity, const Mat<D>& G) {
    set(k, a, b, velocity, G);
    set(k + 1, a, a, velocity, -G);
    set(k + 2, b, a, velocity, G);
    set(k + 3, b, b, velocity, -G);
  }
  // A force on a from a pinned partner, G = df_a/dq_partner: only df_a/dq_a = -G remains.
  void add_anchored(std::size_t a, bool velocity, const Mat<D>& G) {
    set_anchored(extend(1), a, velocity, G);
  }
  // Block k is add_anchored's
  void set_anchored(std::size_t k, std::size_t a, bool velocity, const Mat<D>& G) {
    set(k, a, a, velocity, -G);
  }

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

// The system's threads and its blocks of free particles for them, block i
// holding the particles [start[i], start[i + 1]): blocks_per_thread per
// thread.  A thread done early takes a block its owner has not started (see
// ThreadTeam): with two blocks a share, only from a thread more than twice
// as slow or started late; the long loops of the methods' vector work and
// the linear solvers split finer.  Each boundary between blocks costs the
// springs across it twice (SpringEffect::index_blocks): of 2, 3, 4 and 8
// blocks per thread, 2 and 3 ran rk4 on the 64 x 64 and 128 x 128 stiff
// cloths fastest on 2 threads (within 3% of each other;
// stiff_scale_benchmark), 8 slowest.  With one thread, team is null and
// there are no blocks.
struct ThreadBlocks {
  static constexpr unsigned blocks_per_thread = 2;
  ThreadTeam* team = nullptr;
  std::vector<std::uint32_t> start;
  std::size_t count() const { return start.empty() ? 0 : start.size() - 1; }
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
  // Whether block_forces gives this effect's forces block by block; when
  // every effect does, the system sums them in one loop over the blocks
  virtual bool sums_by_block() const { return false; }
  // f = (set) or f += this effect's forces on the particles of block i
  // (ThreadBlocks), each particle's terms in the order of add_forces; only
  // where sums_by_block()
  virtual void block_forces(std::size_t /*i*/, bool /*set*/, ConstPointsView<D>, ConstPointsView<D>,
                            PointsView<D>) const {
    assert(false && "block_forces of an effect that does not sum by blocks");
  }
  virtual void add_jacobian(ConstPointsView<D> x, ConstPointsView<D> v,
                            JacobianBlocks<D>& J) const = 0;
  virtual void add_energy(ConstPointsView<D> x, Energy& energy) const = 0;
};

// f_a = m_a g on every free particle.
template <int D>
class GravityEffect final : public Effect<D> {
 public:
  // threads: the system's (it outlives the effect)
  GravityEffect(std::vector<double> m, const Vec<D>& g, const ThreadBlocks& threads)
      : m_(std::move(m)), g_(g), threads_(threads) {}
  std::vector<std::string> names() const override { return {"gravity"}; }
  void add_forces(ConstPointsView<D>, ConstPointsView<D>, PointsView<D> f) const override {
    over_particles([&](std::size_t a) { f.col(a) += gravity_force<D>(m_[a], g_); });
  }
  void set_forces(ConstPointsView<D>, ConstPointsView<D>, PointsView<D> f) const override {
    over_particles([&](std::size_t a) { f.col(a) = gravity_force<D>(m_[a], g_); });
  }
  bool sums_by_block() const override { return threads_.count() > 0; }
  void block_forces(std::size_t i, bool set, ConstPointsView<D>, ConstPointsView<D>,
                    PointsView<D> f) const override {
    for (std::size_t a = threads_.start[i]; a < threads_.start[i + 1]; ++a) {
      if (set)
        f.col(a) = gravity_force<D>(m_[a], g_);
      else
        f.col(a) += gravity_force<D>(m_[a], g_);
    }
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
    if (threads_.team)
      threads_.team->run(m_.size(), range);
    else
      range(0, m_.size());
  }

  std::vector<double> m_;  // kg, per free particle
  Vec<D> g_;               // m/s^2
  const ThreadBlocks& threads_;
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

  // threads: the system's, over free_count particles (it outlives the effect)
  SpringEffect(std::vector<PairSpring> pairs, std::vector<AnchoredSpring> anchored,
               std::size_t free_count, const ThreadBlocks& threads)
      : pairs_(std::move(pairs)), anchored_(std::move(anchored)), threads_(threads) {
    if (threads_.team && !index_blocks()) index_incidence(free_count);
  }

  // With a team: true where the forces are summed by blocks of particles in
  // one pass (index_blocks), false where in two (index_incidence)
  bool sums_by_block() const override { return !block_entry_start_.empty(); }
  void block_forces(std::size_t i, bool set, ConstPointsView<D> x_view, ConstPointsView<D> v_view,
                    PointsView<D> f_view) const override {
    const ConstPointsView<D> x = x_view, v = v_view;  // (see add_forces)
    PointsView<D> f = f_view;
    if (set) {
      const std::uint32_t begin = threads_.start[i], end = threads_.start[i + 1];
      f.middleCols(begin, end - begin).setZero();
    }
    for (std::size_t k = block_entry_start_[i]; k < block_entry_start_[i + 1]; ++k) {
      const std::uint32_t e = block_entries_[k];
      const PairSpring& s = pairs_[e >> 2];
      const Vec<D> f_a = pair_force(s, x, v);
      if (e & 1u) f.col(s.a) += f_a;
      if (e & 2u) f.col(s.b) -= f_a;
    }
    for (std::size_t k = block_anchored_start_[i]; k < block_anchored_start_[i + 1]; ++k) {
      const AnchoredSpring& s = anchored_[block_anchored_[k]];
      f.col(s.a) += anchored_force(s, x, v);
    }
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
    if (threads_.team) {
      if (sums_by_block())
        threads_.team->run(threads_.count(), [&](std::size_t first, std::size_t last) {
          for (std::size_t i = first; i < last; ++i) block_forces(i, false, x, v, f);
        });
      else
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

  // Each spring's blocks at their own places, in the order of one thread's
  // loop, the springs split over the team's threads
  void add_jacobian(ConstPointsView<D> x, ConstPointsView<D> v,
                    JacobianBlocks<D>& J) const override {
    // The definite form drops the dampers' position gains: they are not
    // symmetric (Baraff & Witkin 1998, section 5.2)
    const bool definite = J.definite();
    constexpr std::size_t per_pair = Damped ? 8 : 4, per_anchored = Damped ? 2 : 1;
    const std::size_t pairs_first = J.extend(per_pair * pairs_.size());
    const std::size_t anchored_first = J.extend(per_anchored * anchored_.size());
    const auto pair_blocks = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const PairSpring& s = pairs_[i];
        std::size_t k = pairs_first + per_pair * i;
        const Separation<D> sep = separation<D>(x.col(s.a), x.col(s.b));
        Mat<D> K = spring_stiffness<D>(sep, s.k, s.l_ab, definite);
        if constexpr (Damped) {
          if (!definite) K += damper_position_gain<D>(sep, v.col(s.a), v.col(s.b), s.c);
          J.set_pair(k, s.a, s.b, true, damper_velocity_gain<D>(sep, s.c));
          k += 4;
        }
        J.set_pair(k, s.a, s.b, false, K);
      }
    };
    const auto anchored_blocks = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const AnchoredSpring& s = anchored_[i];
        std::size_t k = anchored_first + per_anchored * i;
        const Separation<D> sep = separation<D>(x.col(s.a), s.anchor);
        Mat<D> K = spring_stiffness<D>(sep, s.k, s.l_ab, definite);
        if constexpr (Damped) {
          if (!definite) K += damper_position_gain<D>(sep, v.col(s.a), Vec<D>::Zero(), s.c);
          J.set_anchored(k++, s.a, true, damper_velocity_gain<D>(sep, s.c));
        }
        J.set_anchored(k, s.a, false, K);
      }
    };
    if (threads_.team) {
      threads_.team->run(pairs_.size(), pair_blocks);
      threads_.team->run(anchored_.size(), anchored_blocks);
    } else {
      pair_blocks(0, pairs_.size());
      anchored_blocks(0, anchored_.size());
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

  // For the team's blocks (ThreadBlocks): block i lists every pair spring
  // touching its particles in index order, with the ends that are its own
  // (bit 0: a, bit 1: b), then its particles' anchored springs in index
  // order.  Walking that list adds to each particle what the one-thread loop
  // adds, in its order, in one pass; a spring between two blocks is computed
  // in both.  Where those are more than a quarter of the springs (particles
  // numbered far from their neighbours), the blocks are not used.
  bool index_blocks() {
    const std::vector<std::uint32_t>& start = threads_.start;
    const std::size_t blocks = threads_.count();
    if (blocks == 0 || pairs_.size() >= (std::size_t{1} << 30)) return false;
    const auto block_of = [&](std::uint32_t p) {
      return static_cast<std::size_t>(std::upper_bound(start.begin(), start.end(), p) -
                                      start.begin() - 1);
    };
    std::vector<std::uint32_t> entry_start(blocks + 1, 0), anchored_start(blocks + 1, 0);
    for (const PairSpring& s : pairs_) {
      const std::size_t a = block_of(s.a), b = block_of(s.b);
      ++entry_start[a + 1];
      if (b != a) ++entry_start[b + 1];
    }
    for (const AnchoredSpring& s : anchored_) ++anchored_start[block_of(s.a) + 1];
    for (std::size_t i = 0; i < blocks; ++i) {
      entry_start[i + 1] += entry_start[i];
      anchored_start[i + 1] += anchored_start[i];
    }
    const std::size_t crossing = entry_start.back() - pairs_.size();
    if (4 * crossing > pairs_.size()) return false;
    block_entries_.resize(entry_start.back());
    block_anchored_.resize(anchored_start.back());
    std::vector<std::uint32_t> next(entry_start.begin(), entry_start.end() - 1);
    for (std::uint32_t k = 0; k < pairs_.size(); ++k) {
      const std::size_t a = block_of(pairs_[k].a), b = block_of(pairs_[k].b);
      block_entries_[next[a]++] = k << 2 | (b == a ? 3u : 1u);
      if (b != a) block_entries_[next[b]++] = k << 2 | 2u;
    }
    next.assign(anchored_start.begin(), anchored_start.end() - 1);
    for (std::uint32_t k = 0; k < anchored_.size(); ++k)
      block_anchored_[next[block_of(anchored_[k].a)]++] = k;
    block_entry_start_ = std::move(entry_start);
    block_anchored_start_ = std::move(anchored_start);
    return true;
  }

  // For each particle, its pair springs in index order (where it is b, it
  // takes -f_a), then its anchored springs in index order: the order in
  // which the one-thread loop above adds to it.  And the pair springs again,
  // sorted by their a (the springs each particle owns), whose f_a the thread
  // running that particle's block computes: a block's springs are then
  // consecutive in memory, and the sums read mostly forces the same thread
  // computed.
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
    const auto owners = [&](auto&& add) {
      for (std::uint32_t s = 0; s < pairs_.size(); ++s) add(pairs_[s].a, s);
    };
    std::vector<std::uint32_t> owned;  // spring indices by owner
    count_into(owned_start_, owners);
    fill(owned_start_, owned, owners);
    owned_pairs_.resize(owned.size());
    std::vector<std::uint32_t> place(pairs_.size());  // spring s is owned_pairs_[place[s]]
    for (std::uint32_t k = 0; k < owned.size(); ++k) {
      owned_pairs_[k] = pairs_[owned[k]];
      place[owned[k]] = k;
    }
    const auto pair_ends = [&](auto&& add) {
      for (std::uint32_t s = 0; s < pairs_.size(); ++s)
        add(pairs_[s].a, 2 * place[s]), add(pairs_[s].b, 2 * place[s] + 1);
    };
    const auto anchors = [&](auto&& add) {
      for (std::uint32_t s = 0; s < anchored_.size(); ++s) add(anchored_[s].a, s);
    };
    count_into(pair_start_, pair_ends);
    fill(pair_start_, pair_of_, pair_ends);
    count_into(anchored_start_, anchors);
    fill(anchored_start_, anchored_of_, anchors);
    pair_forces_.resize(D, static_cast<Eigen::Index>(pairs_.size()));
  }

  // The same sums on the team: each pair spring's f_a once, in the block of
  // its a, then each particle's sum in its one-thread order.  f_p - f_a is
  // written f_p + (-1) f_a, the same number (negation is exact), so the sum
  // has no branch on the sign.
  void add_forces_by_particle(const ConstPointsView<D>& x, const ConstPointsView<D>& v,
                              PointsView<D>& f) const {
    const std::size_t particles = pair_start_.size() - 1;
    threads_.team->run(particles, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = owned_start_[begin]; k < owned_start_[end]; ++k)
        pair_forces_.col(k) = pair_force(owned_pairs_[k], x, v);
    });
    threads_.team->run(particles, [&](std::size_t begin, std::size_t end) {
      for (std::size_t p = begin; p < end; ++p) {
        Vec<D> f_p = f.col(p);
        for (std::size_t k = pair_start_[p]; k < pair_start_[p + 1]; ++k) {
          const std::uint32_t e = pair_of_[k];
          const double sign = 1.0 - 2.0 * static_cast<double>(e & 1u);  // b takes -f_a
          f_p += sign * pair_forces_.col(e >> 1);
        }
        for (std::size_t k = anchored_start_[p]; k < anchored_start_[p + 1]; ++k)
          f_p += anchored_force(anchored_[anchored_of_[k]], x, v);
        f.col(p) = f_p;
      }
    });
  }

  std::vector<PairSpring> pairs_;
  std::vector<AnchoredSpring> anchored_;
  const ThreadBlocks& threads_;
  // With a team, by blocks: the lists above
  std::vector<std::uint32_t> block_entry_start_, block_entries_, block_anchored_start_,
      block_anchored_;
  // With a team, in two passes: the incidence above, the pair springs by owner and their
  // forces f_a in that order, D x pairs
  std::vector<std::uint32_t> pair_start_, pair_of_, owned_start_, anchored_start_, anchored_of_;
  std::vector<PairSpring> owned_pairs_;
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
