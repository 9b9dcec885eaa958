#pragma once
// Spring between particles a and b, stiffness k (N/m), rest length l_ab (m):
//   f_a = k (|p_b - p_a| - l_ab) / |p_b - p_a| (p_b - p_a) = k (L - l_ab) d,
//   f_b = -f_a.
// Potential energy (1/2) k (L - l_ab)^2.

#include "separation.hpp"

namespace stepwise::particles {

// f_a = k (L - l_ab) d
template <int D>
inline Vec<D> spring_force(const Separation<D>& s, double k, double l_ab) {
  return (k * (s.L - l_ab)) * s.d;
}

// Add f_a to f.col(a) and f_b = -f_a to f.col(b).
template <int D>
inline void add_spring(std::size_t a, std::size_t b, double k, double l_ab,
                       const ConstPointsView<D>& x, PointsView<D>& f) {
  const Vec<D> f_a = spring_force(separation<D>(x.col(a), x.col(b)), k, l_ab);
  f.col(a) += f_a;
  f.col(b) -= f_a;
}

// K = df_a/dp_b = k [(1 - l_ab/L) I + (l_ab/L) d d^T];  df_a/dp_a = -K.
// (Zero at coincident points, where the force is taken as zero.)
// K's eigenvalues are k along d and k (1 - l_ab/L) across it: negative for a
// compressed spring (L < l_ab), whose buckling makes the pair's stiffness
// indefinite.  The definite form keeps k along d and nothing across it
// there (Choi & Ko, "Stable but Responsive Cloth", SIGGRAPH 2002, section 5).
template <int D>
inline Mat<D> spring_stiffness(const Separation<D>& s, double k, double l_ab,
                               bool definite = false) {
  if (s.L <= coincident_distance) return Mat<D>::Zero();
  const double ratio = l_ab * s.inverse_L;
  if (definite && ratio > 1.0) return k * s.d * s.d.transpose();  // k d d^T: along d only
  return k * ((1.0 - ratio) * Mat<D>::Identity() + ratio * s.d * s.d.transpose());
}

// (1/2) k (L - l_ab)^2  (J)
inline double spring_energy(double L, double k, double l_ab) {
  return 0.5 * k * (L - l_ab) * (L - l_ab);
}

}  // namespace stepwise::particles
