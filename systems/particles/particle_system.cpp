#include "particle_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../../integrators/usage_error.hpp"
#include "effects.hpp"

namespace stepwise::particles {
namespace {

template <int D>
Vec<D> head(const Eigen::Vector3d& v) {
  return v.head<D>();
}

template <int D>
class ParticleSystemD final : public ParticleSystem {
 public:
  // The effects refer to threads_, a member: the system stays where it is built
  ParticleSystemD(const ParticleSystemD&) = delete;
  ParticleSystemD& operator=(const ParticleSystemD&) = delete;
  ParticleSystemD(const Scene& scene, const ParticleSystemOptions& options)
      : ParticleSystem(D, scene.particles.size(), count_free(scene)), name_("scene " + scene.name) {
    // Number the free particles in scene order; pinned ones keep their place
    const std::size_t N = scene.particles.size();
    free_index_.assign(N, not_free);
    for (std::size_t i = 0; i < N; ++i) {
      const ParticleSpec& particle = scene.particles[i];
      if (particle.pinned) continue;
      free_index_[i] = static_cast<std::uint32_t>(m_.size());
      m_.push_back(particle.mass);
    }
    inverse_m_.resize(m_.size());
    for (std::size_t a = 0; a < m_.size(); ++a) inverse_m_[a] = 1.0 / m_[a];
    p_all_.resize(D, static_cast<Eigen::Index>(N));
    for (std::size_t i = 0; i < N; ++i) p_all_.col(i) = head<D>(scene.particles[i].position);

    const unsigned threads = options.threads > 0 ? options.threads : hardware_threads();
    if (threads > 1 && m_.size() >= ParticleSystemOptions::parallel_minimum) {
      team_ = std::make_unique<ThreadTeam>(threads);
      // The derivative's loops run on the team unless the scene collides:
      // the contact search runs on one thread, and handing the state between
      // the cores around it cost more than the springs' loops saved (rk4 on
      // a 64 x 64 cloth of colliding particles, 0.1 s: 2.42 s on one thread,
      // 2.47 to 2.67 s on two; 4096 balls: 2.2 s against 2.4 to 3.2 s)
      if (!scene.collision_stiffness) {
        threads_.team = team_.get();
        const unsigned blocks = team_->size() * ThreadBlocks::blocks_per_thread;
        for (unsigned i = 0; i <= blocks; ++i)
          threads_.start.push_back(
              static_cast<std::uint32_t>(ThreadTeam::share_begin(m_.size(), blocks, i)));
      }
    }
    // Only the effects the scene calls for
    if (scene.gravity) {
      g_ = head<D>(*scene.gravity);
      effects_.push_back(std::make_unique<GravityEffect<D>>(m_, g_, threads_));
    }
    add_springs<false>(scene);
    add_springs<true>(scene);
    if (scene.collision_stiffness) add_collisions(scene, options);
    sums_by_block_ = threads_.team && !effects_.empty() &&
                     std::all_of(effects_.begin(), effects_.end(),
                                 [](const auto& effect) { return effect->sums_by_block(); });
    for (const auto& effect : effects_)
      for (const std::string& n : effect->names())
        if (std::find(effect_names_.begin(), effect_names_.end(), n) == effect_names_.end())
          effect_names_.push_back(n);
    // The magnitude up to which energies and forces stay finite
    double C = 1.0;
    for (const double m : m_) C += m * (1.0 + g_.norm());
    for (const SpringSpec& s : scene.springs) C += 4.0 * s.k + s.c;
    if (scene.collision_stiffness) {
      std::size_t colliders = 0;
      for (const ParticleSpec& particle : scene.particles) colliders += particle.radius > 0.0;
      C += 4.0 * *scene.collision_stiffness * static_cast<double>(colliders);
    }
    largest_finite_magnitude_ = 1e150 / (3.0 * std::sqrt(C));
    y0_.resize(dimension());
    PointsView<D> x0 = positions<D>(std::span<double>(y0_));
    PointsView<D> v0 = velocities<D>(std::span<double>(y0_));
    for (std::size_t i = 0; i < N; ++i) {
      if (free_index_[i] == not_free) continue;
      x0.col(free_index_[i]) = head<D>(scene.particles[i].position);
      v0.col(free_index_[i]) = head<D>(scene.particles[i].velocity);
    }
  }

  std::string name() const override { return name_; }
  unsigned threads() const override { return team_ ? team_->size() : 1; }

  // Each block of particles, their positions and their velocities, on the
  // team's shares of the particles: those of evaluate_derivative's loops, so
  // mostly on the thread that summed their forces
  void run_parts(const void* body, PartTask task) const override {
    if (!threads_.team) {
      task(body, 0, dimension());
      return;
    }
    const std::size_t half = second_order_size();
    threads_.team->run(inverse_m_.size(), [&](std::size_t begin, std::size_t end) {
      task(body, D * begin, D * end);
      task(body, half + D * begin, half + D * end);
    });
  }
  void run_ranges(std::size_t n, const void* body, PartTask task) const override {
    if (!team_) {
      task(body, 0, n);
      return;
    }
    team_->run(n, [&](std::size_t begin, std::size_t end) { task(body, begin, end); });
  }
  const std::vector<std::string>& effects() const override { return effect_names_; }

  void initial_state(std::span<double> y0) const override {
    std::copy(y0_.begin(), y0_.end(), y0.begin());
  }

  void scene_state(std::span<const double> y, std::span<double> p_all,
                   std::span<double> v_all) const override {
    const ConstPointsView<D> x = positions<D>(y), v = velocities<D>(y);
    PointsView<D> p(p_all.data(), D, p_all_.cols()), w(v_all.data(), D, p_all_.cols());
    for (Eigen::Index i = 0; i < p_all_.cols(); ++i) {
      const std::uint32_t a = free_index_[static_cast<std::size_t>(i)];
      p.col(i) = a == not_free ? Vec<D>(p_all_.col(i)) : Vec<D>(x.col(a));
      w.col(i) = a == not_free ? Vec<D>::Zero() : Vec<D>(v.col(a));
    }
  }

  Energy energy(std::span<const double> y) const override {
    const ConstPointsView<D> x = positions<D>(y), v = velocities<D>(y);
    Energy energy;
    for (std::size_t a = 0; a < m_.size(); ++a)
      energy.kinetic += 0.5 * m_[a] * v.col(a).squaredNorm();
    for (const auto& effect : effects_) effect->add_energy(x, energy);
    return energy;
  }

  double energy_scale(std::span<const double> y) const override {
    const Energy E = energy(y);
    double scale =
        std::abs(E.kinetic) + std::abs(E.gravity) + std::abs(E.spring) + std::abs(E.collision);
    if (g_.squaredNorm() > 0.0) {
      // M |g| L over the box of every particle, pinned ones included
      std::vector<double> p(D * particle_count()), v(D * particle_count());
      scene_state(y, p, v);
      const Eigen::Map<const Eigen::Matrix<double, D, Eigen::Dynamic>> all(
          p.data(), D, static_cast<Eigen::Index>(particle_count()));
      const double L = (all.rowwise().maxCoeff() - all.rowwise().minCoeff()).norm();
      double M = 0.0;
      for (const double m : m_) M += m;
      scale += M * g_.norm() * L;
    }
    return scale;
  }

  Eigen::Vector3d momentum(std::span<const double> y) const override {
    const ConstPointsView<D> v = velocities<D>(y);
    Eigen::Vector3d P = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < m_.size(); ++a) P.head<D>() += m_[a] * v.col(a);
    return P;
  }

 protected:
  // p_a' = v_a;  v_a' = f_a / m_a with f summed over the effects.  Where
  // every effect sums by blocks (gravity, springs), one loop over the blocks
  // sums them and finishes each block, in each particle's one-thread order.
  void evaluate_derivative(double, std::span<const double> y,
                           std::span<double> dydt) const override {
    const ConstPointsView<D> x = positions<D>(y), v = velocities<D>(y);
    PointsView<D> dx = positions<D>(dydt), f = velocities<D>(dydt);
    const auto finish = [&](std::size_t begin, std::size_t end) {
      for (std::size_t a = begin; a < end; ++a) {
        dx.col(a) = v.col(a);
        f.col(a) *= inverse_m_[a];
      }
    };
    if (sums_by_block_) {
      threads_.team->run(threads_.count(), [&](std::size_t first, std::size_t last) {
        for (std::size_t i = first; i < last; ++i) {
          for (std::size_t e = 0; e < effects_.size(); ++e)
            effects_[e]->block_forces(i, e == 0, x, v, f);
          finish(threads_.start[i], threads_.start[i + 1]);
        }
      });
      return;
    }
    if (effects_.empty())
      f.setZero();
    else
      effects_.front()->set_forces(x, v, f);
    for (std::size_t e = 1; e < effects_.size(); ++e) effects_[e]->add_forces(x, v, f);
    if (threads_.team)
      threads_.team->run(inverse_m_.size(), finish);
    else
      finish(0, inverse_m_.size());
  }

  // J = [0 I; M^-1 df/dp  M^-1 df/dv], assembled from the effects' blocks.
  // While the effects give their entries at the same places in the same
  // order (springs do not change; contacts do), J is filled by values alone,
  // in the order the full assembly adds them, so its sums are the same.
  void evaluate_sparse_jacobian(double, std::span<const double> y,
                                SparseMatrixCsr& J) const override {
    assemble_jacobian(y, J, false);
  }
  void evaluate_definite_sparse_jacobian(double, std::span<const double> y,
                                         SparseMatrixCsr& W) const override {
    assemble_jacobian(y, W, true);
  }

  void assemble_jacobian(std::span<const double> y, SparseMatrixCsr& J, bool definite) const {
    const ConstPointsView<D> x = positions<D>(y), v = velocities<D>(y);
    const std::size_t n = dimension(), half = second_order_size();
    blocks_.clear();
    blocks_.set_free_count(inverse_m_.size());
    blocks_.set_definite(definite);
    for (const auto& effect : effects_) effect->add_jacobian(x, v, blocks_);
    const auto& places = blocks_.places();
    if (pattern_row_start_.size() != n + 1 || places != pattern_places_) assemble_pattern(n, half);
    J.rows = J.cols = n;
    J.row_start = pattern_row_start_;
    J.column = pattern_column_;
    J.value.assign(J.column.size(), 0.0);
    for (std::size_t r = 0; r < half; ++r) J.value[J.row_start[r] + 1] = 1.0;  // p' = v
    // Row i of block k, times 1/m_a, into the D slots from block_offset_[k] of
    // J's row half + D a + i; each slot's terms in the blocks' order, particle
    // a's blocks in their order (row_blocks_), so any split of the
    // particles over the threads sums as one thread
    const double* values = blocks_.values().data();
    for_each_range(inverse_m_.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t a = begin; a < end; ++a) {
        const double w = inverse_m_[a];
        for (std::size_t b = row_fill_[a]; b < row_fill_[a + 1]; ++b) {
          const std::uint32_t k = row_blocks_[b];
          const double* value = values + std::size_t{k} * D * D;
          for (int i = 0; i < D; ++i, value += D) {
            double* slot = J.value.data() + J.row_start[half + D * a + i] + block_offset_[k];
            for (int j = 0; j < D; ++j) slot[j] += value[j] * w;
          }
        }
      }
    });
  }

  // J's pattern from the blocks' places: particle a's column blocks, sorted
  // and distinct, each spread over D columns in each of a's D rows.  Every row
  // keeps its diagonal entry, zero or not: implicit solvers form I - gamma J
  // in place only when the diagonal is already in the pattern (a lone zero
  // where no block holds a's own velocity).
  void assemble_pattern(std::size_t n, std::size_t half) const {
    const auto& places = blocks_.places();
    const std::size_t free_count = inverse_m_.size();
    pattern_places_ = places;
    // Bucket the blocks by row (counting sort), then sort each short row by column
    row_fill_.assign(free_count + 1, 0);
    for (const auto& p : places) ++row_fill_[p.row + 1];
    for (std::size_t a = 0; a < free_count; ++a) row_fill_[a + 1] += row_fill_[a];
    by_row_.resize(places.size());
    row_next_.assign(row_fill_.begin(), row_fill_.end() - 1);
    for (std::size_t k = 0; k < places.size(); ++k)
      by_row_[row_next_[places[k].row]++] = static_cast<std::uint32_t>(k);
    row_blocks_ = by_row_;  // each row's blocks in their order, before by_row_ is sorted
    block_offset_.resize(places.size());
    pattern_row_start_.assign(n + 1, 0);
    pattern_column_.clear();
    // Rows of p' = v: the zero diagonal, and 1 at the matching velocity
    for (std::size_t r = 0; r < half; ++r) {
      pattern_column_.push_back(r);
      pattern_column_.push_back(half + r);
      pattern_row_start_[r + 1] = pattern_column_.size();
    }
    for (std::size_t a = 0; a < free_count; ++a) {
      const auto begin = by_row_.begin() + static_cast<std::ptrdiff_t>(row_fill_[a]);
      const auto end = by_row_.begin() + static_cast<std::ptrdiff_t>(row_fill_[a + 1]);
      std::sort(begin, end, [&](std::uint32_t p, std::uint32_t q) {
        return places[p].column < places[q].column;
      });
      const std::size_t own = free_count + a;  // the block of a's velocity
      for (int i = 0; i < D; ++i) {
        const std::size_t row = half + D * a + i, start = pattern_column_.size();
        bool diagonal_placed = false;
        const auto place_diagonal = [&](std::size_t next_block) {
          if (diagonal_placed || next_block < own) return;
          if (next_block > own) pattern_column_.push_back(row);  // a lone zero
          diagonal_placed = true;
        };
        for (auto k = begin; k != end; ++k) {
          const std::size_t column = places[*k].column;
          if (k == begin || places[*(k - 1)].column != column) {
            place_diagonal(column);
            for (int j = 0; j < D; ++j) pattern_column_.push_back(D * column + j);
          }
          block_offset_[*k] = static_cast<std::uint32_t>(pattern_column_.size() - D - start);
        }
        place_diagonal(std::numeric_limits<std::size_t>::max());
        pattern_row_start_[row + 1] = pattern_column_.size();
      }
    }
  }

 private:
  static constexpr std::uint32_t not_free = std::numeric_limits<std::uint32_t>::max();

  static std::size_t count_free(const Scene& scene) {
    return static_cast<std::size_t>(std::count_if(scene.particles.begin(), scene.particles.end(),
                                                  [](const ParticleSpec& p) { return !p.pinned; }));
  }

  // The springs with (Damped) or without dampers, packed for the force loop
  template <bool Damped>
  void add_springs(const Scene& scene) {
    using Effect = SpringEffect<D, Damped>;
    std::vector<typename Effect::PairSpring> pairs;
    std::vector<typename Effect::AnchoredSpring> anchored;
    for (const SpringSpec& s : scene.springs) {
      if ((s.c > 0.0) != Damped) continue;
      const std::uint32_t a = free_index_[s.a], b = free_index_[s.b];
      if (a != not_free && b != not_free)
        pairs.push_back({a, b, s.k, s.l_ab, s.c});
      else if (a != not_free)
        anchored.push_back({p_all_.col(s.b), a, s.k, s.l_ab, s.c});
      else if (b != not_free)
        anchored.push_back({p_all_.col(s.a), b, s.k, s.l_ab, s.c});
      // (a spring between two pinned particles moves nothing)
    }
    if (!pairs.empty() || !anchored.empty())
      effects_.push_back(
          std::make_unique<Effect>(std::move(pairs), std::move(anchored), m_.size(), threads_));
  }

  void add_collisions(const Scene& scene, const ParticleSystemOptions& options) {
    std::vector<std::uint32_t> colliders;
    std::vector<double> r;
    std::vector<std::size_t> pinned;
    for (std::size_t i = 0; i < scene.particles.size(); ++i) {
      if (!(scene.particles[i].radius > 0.0)) continue;
      if (free_index_[i] == not_free) {
        pinned.push_back(i);
      } else {
        colliders.push_back(free_index_[i]);
        r.push_back(scene.particles[i].radius);
      }
    }
    Eigen::Matrix<double, D, Eigen::Dynamic> pinned_p(D, static_cast<Eigen::Index>(pinned.size()));
    for (std::size_t k = 0; k < pinned.size(); ++k) {
      pinned_p.col(k) = p_all_.col(pinned[k]);
      r.push_back(scene.particles[pinned[k]].radius);
    }
    std::vector<typename CollisionEffect<D>::Wall> walls;
    for (const WallSpec& w : scene.walls) {
      // The normal in this dimension's coordinates, made unit without overflow
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n.head<D>() = w.normal.head<D>();
      walls.push_back({head<D>(w.point), head<D>(unit_normal(n))});
    }
    effects_.push_back(std::make_unique<CollisionEffect<D>>(
        *scene.collision_stiffness, std::move(colliders), std::move(r), std::move(pinned_p),
        std::move(walls), options.contact_search));
  }

  std::string name_;
  std::vector<std::uint32_t> free_index_;           // scene particle -> free particle (or not_free)
  std::vector<double> m_, inverse_m_;               // per free particle
  Vec<D> g_ = Vec<D>::Zero();                       // gravity, m/s^2 (zero without it)
  Eigen::Matrix<double, D, Eigen::Dynamic> p_all_;  // initial positions of all particles
  std::vector<double> y0_;
  std::unique_ptr<ThreadTeam> team_;  // null: one thread (it outlives the effects using it)
  ThreadBlocks threads_;              // the derivative's team (team_ or none) and its blocks
  std::vector<std::unique_ptr<Effect<D>>> effects_;
  bool sums_by_block_ = false;  // every effect sums by blocks (evaluate_derivative)
  std::vector<std::string> effect_names_;
  mutable JacobianBlocks<D> blocks_;
  // The pattern of the last assembly: the blocks' places, J's rows and
  // columns, and each block's offset in its rows.  While building it: the
  // blocks bucketed by row, and the bucket starts and fill cursors.
  mutable std::vector<typename JacobianBlocks<D>::Place> pattern_places_;
  mutable std::vector<std::size_t> pattern_row_start_, pattern_column_;
  mutable std::vector<std::uint32_t> block_offset_, by_row_, row_blocks_;
  mutable std::vector<std::size_t> row_fill_, row_next_;
};

}  // namespace

std::unique_ptr<ParticleSystem> make_particle_system(const Scene& scene,
                                                     const ParticleSystemOptions& options) {
  check_scene(scene);
  if (options.threads > ParticleSystemOptions::max_threads)
    throw UsageError("threads must be at most " +
                     std::to_string(ParticleSystemOptions::max_threads) + ", not " +
                     std::to_string(options.threads));
  if (scene.dimension == 2) return std::make_unique<ParticleSystemD<2>>(scene, options);
  return std::make_unique<ParticleSystemD<3>>(scene, options);
}

}  // namespace stepwise::particles
