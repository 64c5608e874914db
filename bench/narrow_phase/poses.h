// bench/narrow_phase/poses.h -- host-only, seeded, deterministic pose generator for narrow-phase
// benchmarks and accuracy sweeps (shared with the CGAL EPECK/EPICK columns of tools/).
//
// Bed-like pairs: Haar-uniform orientations (Shoemake), a uniform random direction from A to B, and the
// centre distance set from the touching distance d0 along that direction (found by bisection on V > 0):
//   touching pairs:   d = d0 - depth, depth = 10^U(-4,-2) * L   (L = cube root of the mean volume)
//   neighbour pairs:  d = d0 + U(0.001,1) * max(r_A + r_B - d0, 0.1 L)   (V = 0; inside the bounding
//                     spheres for polyhedra, just outside them for spheres)
// Random numbers come from std::mt19937_64 (fully specified by the standard) turned into doubles by
// bit arithmetic here, not by std:: distributions, so the poses are identical on every platform.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "polyhedron_core/compound.h"

namespace pcore_bench {
using namespace pcore;

struct PairPose {
  Pose a, b;
  int touching;      // 1: generated as a touching pair, 0: as a non-touching neighbour
  double depth_rel;  // depth / L for touching pairs, gap / L (negative) for neighbours
};

class PoseRng {
 public:
  explicit PoseRng(uint64_t seed) : g_(seed) {}
  double uniform() { return double(g_() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double normal() {                                                           // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  Quat quat() {  // Shoemake: uniform on SO(3)
    const double u1 = uniform(), u2 = 6.283185307179586 * uniform(), u3 = 6.283185307179586 * uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
  }
  Vec3 unit() {
    for (;;) {
      const Vec3 v{normal(), normal(), normal()};
      const double n = norm(v);
      if (n > 1e-12) return v * (1.0 / n);
    }
  }

 private:
  std::mt19937_64 g_;
};

// Touching distance of B from A along dir (A at the origin), to ~1e-15 of the radii.
inline double touching_distance(const Shape& A, const Quat& qa, const Shape& B, const Quat& qb, const Vec3& dir) {
  double lo = 0.0, hi = A.radius + B.radius;
  if (A.kind == SHAPE_SPHERE && B.kind == SHAPE_SPHERE) return hi;
  const Pose pa{{0.0, 0.0, 0.0}, qa};
  for (int it = 0; it < 64 && hi - lo > 1e-15 * (A.radius + B.radius); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (overlap_volume_shape(A, pa, B, Pose{dir * mid, qb}) > 0.0) lo = mid;
    else hi = mid;
  }
  return hi;
}

// n pairs, a fraction frac_neighbours of them non-touching neighbours. A sits at a seeded random
// position (so that world coordinates are not trivially zero).
inline std::vector<PairPose> make_bed_poses(const Shape& A, const Shape& B, int n, uint64_t seed,
                                            double frac_neighbours = 0.0) {
  PoseRng rng(seed);
  std::vector<PairPose> out;
  out.reserve(size_t(n));
  const double L = std::cbrt(0.5 * (A.volume + B.volume));
  for (int i = 0; i < n; ++i) {
    const Quat qa = rng.quat(), qb = rng.quat();
    const Vec3 dir = rng.unit();
    const Vec3 xa{L * (rng.uniform() - 0.5), L * (rng.uniform() - 0.5), L * (rng.uniform() - 0.5)};
    const double d0 = touching_distance(A, qa, B, qb, dir);
    const bool neighbour = rng.uniform() < frac_neighbours;
    PairPose p;
    p.touching = neighbour ? 0 : 1;
    if (neighbour) {
      const double range = std::max(A.radius + B.radius - d0, 0.1 * L);  // spheres: d0 = r_A + r_B
      const double gap = (0.001 + 0.999 * rng.uniform()) * range;
      p.depth_rel = -gap / L;
      p.a = Pose{xa, qa};
      p.b = Pose{xa + dir * (d0 + gap), qb};
    } else {
      const double depth = std::pow(10.0, -4.0 + 2.0 * rng.uniform()) * L;
      p.depth_rel = depth / L;
      p.a = Pose{xa, qa};
      p.b = Pose{xa + dir * (d0 - depth), qb};
    }
    out.push_back(p);
  }
  return out;
}

// B's poses after one step of a settled bed: every touching pair's B moved by 1e-9 L and turned by
// 1e-9 rad about a random axis (seed 4711), so that the caches built at the original poses stay valid
// (warm caches: overlap_warm.h; the step is far inside their margins).
inline std::vector<Pose> settled_step(const std::vector<PairPose>& poses, double L) {
  PoseRng rng(4711);
  std::vector<Pose> moved;
  moved.reserve(poses.size());
  for (const PairPose& p : poses) {
    const Vec3 ax = rng.unit();
    const double h = 0.5e-9;
    Pose b = p.b;
    b.x = b.x + rng.unit() * (1e-9 * L);
    b.q = normalise(Quat{std::cos(h), ax.x * std::sin(h), ax.y * std::sin(h), ax.z * std::sin(h)} * b.q);
    moved.push_back(b);
  }
  return moved;
}

// The caches of the LAMMPS pair style for n pairs of A and B (a separation cache and a warm cache per
// piece pair), dense as in its contact history: pair i's piece pair (k, l) at i * P + k * stride + l.
struct PairCaches {
  int stride, per_pair;
  std::vector<SeparationCache> sep;
  std::vector<WarmCache> warm;
  PairCaches(size_t n, const Shape& A, const Shape& B)
      : stride(B.npieces), per_pair(A.npieces * B.npieces), sep(n * size_t(per_pair), SeparationCache{0, {0.0, 0.0, 0.0}}),
        warm(n * size_t(per_pair), WarmCache{}) {}
  SeparationCache* sep_of(size_t i) { return &sep[i * size_t(per_pair)]; }
  WarmCache* warm_of(size_t i) { return &warm[i * size_t(per_pair)]; }
};

// overlap_pieces_cached as pair_style polyhedron/volume calls it (warm: with warm caches, as for convex
// shapes with `warm yes`); returns the sum of the piece volumes.
inline double pieces_cached_volume(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, PairCaches& c,
                                   size_t i, bool warm) {
  constexpr int kP = kMaxPieces * kMaxPieces;
  PieceContact pc[kP];
  const int m = warm ? overlap_pieces_cached<detail::kPathEdgeFirst, true>(A, pa, B, pb, pc, kP, c.sep_of(i), c.stride,
                                                                          c.warm_of(i))
                     : overlap_pieces_cached(A, pa, B, pb, pc, kP, c.sep_of(i), c.stride);
  double s = 0.0;
  for (int j = 0; j < m; ++j) s += pc[j].c.volume;
  return s;
}

}  // namespace pcore_bench
