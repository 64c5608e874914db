// Fuzz of the core kernel (pcore::overlap_convex_rel) against the exact reference (pcore_exact).
// Shared by test_fuzz (unit, ~1e5 pairs) and test_fuzz_long (long, 1e7 pairs).
#pragma once
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "exact/exact_core.h"
#include "polyhedron_core/builtin_host.h"
#include "polyhedron_core/overlap.h"

namespace fuzz {

using pcore::Contact;
using pcore::Convex;
using pcore::Quat;
using pcore::Vec3;

constexpr double kU = 1.1102230246251565e-16;  // 2^-53

struct Stats {
  long pairs = 0, overlapping = 0, failures = 0, nonfinite = 0, s_unchecked = 0;
  double max_rel_v = 0, max_rel_s = 0;    // |V-V_ex|/V_ex, |S-S_ex|/|S_ex| (where > 0)
  double max_ratio_v = 0, max_ratio_s = 0;  // error / tolerance
  std::string worst_v, worst_s;           // descriptions of the worst pairs (by tolerance ratio)
  void merge(const Stats& o) {
    pairs += o.pairs; overlapping += o.overlapping; failures += o.failures; nonfinite += o.nonfinite;
    s_unchecked += o.s_unchecked;
    max_rel_v = std::max(max_rel_v, o.max_rel_v); max_rel_s = std::max(max_rel_s, o.max_rel_s);
    if (o.max_ratio_v > max_ratio_v) worst_v = o.worst_v;
    if (o.max_ratio_s > max_ratio_s) worst_s = o.worst_s;
    max_ratio_v = std::max(max_ratio_v, o.max_ratio_v); max_ratio_s = std::max(max_ratio_s, o.max_ratio_s);
  }
  void print(const char* what) const {
    std::printf("[fuzz %s] pairs %ld overlapping %ld failures %ld nonfinite %ld (S not asserted: %ld)\n"
                "[fuzz %s] max rel err V %.3e  S %.3e ; max err/tol V %.3e  S %.3e\n",
                what, pairs, overlapping, failures, nonfinite, s_unchecked, what, max_rel_v, max_rel_s, max_ratio_v,
                max_ratio_s);
    if (!worst_v.empty()) std::printf("[fuzz %s] worst V: %s\n", what, worst_v.c_str());
    if (!worst_s.empty()) std::printf("[fuzz %s] worst S: %s\n", what, worst_s.c_str());
  }
};

inline Quat haar(std::mt19937_64& rng) {  // Shoemake
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double u1 = U(rng), u2 = 2 * M_PI * U(rng), u3 = 2 * M_PI * U(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}

inline Quat axis_angle(Vec3 ax, double ang) {
  ax = ax * (1.0 / pcore::norm(ax));
  const double s = std::sin(ang / 2);
  return {std::cos(ang / 2), ax.x * s, ax.y * s, ax.z * s};
}

inline double longest_edge(const Convex& c) {
  double l = 0;
  for (int f = 0; f < c.nf; ++f)
    for (int k = c.loop_start[f]; k < c.loop_start[f + 1]; ++k) {
      const int n = (k + 1 < c.loop_start[f + 1]) ? k + 1 : c.loop_start[f];
      l = std::max(l, pcore::norm(c.v[c.loop[k]] - c.v[c.loop[n]]));
    }
  return l;
}

inline bool finite_contact(const Contact& c) {
  const double x[] = {c.volume, c.centroid.x, c.centroid.y, c.centroid.z, c.area_vector.x, c.area_vector.y,
                      c.area_vector.z, c.contact_area, c.normal.x, c.normal.y, c.normal.z, c.moment_a.x,
                      c.moment_a.y, c.moment_a.z, c.surface_area};
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// Number of same-oriented face pairs (f of A, g of B) that are coplanar to ~1e-9 in doubles.
inline int near_coplanar_pairs(const Convex& A, const Convex& B, const pcore::Mat3& r, const Vec3& x_rel) {
  int n = 0;
  const double R = A.radius + B.radius;
  for (int g = 0; g < B.nf; ++g) {
    const Vec3 ng = pcore::mat_mul(r, B.n[g]);
    const double dg = B.d[g] + pcore::dot(ng, x_rel);
    for (int f = 0; f < A.nf; ++f)
      if (pcore::dot(A.n[f], ng) > 0 && pcore::norm(pcore::cross(A.n[f], ng)) <= 1e-9 &&
          std::fabs(A.d[f] - dg) <= 1e-9 * R)
        ++n;
  }
  return n;
}

// One pair in A's body frame. check_s = false for near-coplanar rotated poses, where S is legitimately
// discontinuous (SPEC §5: S may jump at coplanar poses) and the exact reference resolves 1e-16 tilts.
inline void check_pair(const Convex& A, const Convex& B, const Quat& q_rel, const Vec3& x_rel, bool check_s,
                       const char* tag, Stats& st, bool exact_coplanar = false) {
  const Contact c = pcore::overlap_convex_rel(A, B, q_rel, x_rel);
  const pcore::Mat3 r = pcore::quat_to_matrix(q_rel);
  const pexact::Result e =
      pexact::overlap(pexact::vertices_of(A), pexact::vertices_in_a(B, r, x_rel), pexact::Route::Exact);
  ++st.pairs;
  if (!finite_contact(c)) {
    ++st.nonfinite;
    ++st.failures;
    return;
  }
  if (e.overlap) ++st.overlapping;
  const double R = A.radius + B.radius, ell = std::max(longest_edge(A), longest_edge(B));
  const double ev = std::fabs(c.volume - e.volume);
  const double tv = 1e-10 * e.volume + 64 * kU * R * e.contact_area;
  const Vec3 se = {e.area_vector[0], e.area_vector[1], e.area_vector[2]};
  const double es = pcore::norm(c.area_vector - se);
  const double ts = 1e-10 * pcore::norm(se) + 64 * kU * R * ell;
  // relative errors where they mean something (the values well above their absolute floors)
  if (e.volume > 100 * tv) st.max_rel_v = std::max(st.max_rel_v, ev / e.volume);
  // First touch to rounding: when V_ex itself is within the V tolerance of 0, the kernel may report
  // no contact (S = 0) or the touching face's S; S is discontinuous there (SPEC §5), so not asserted.
  if (e.volume <= tv || c.volume <= tv) check_s = false;
  // Nearly coplanar same-oriented faces (rounded rotations, non-exact symmetric coordinates, rounded
  // shifts): S is ill-conditioned there (SPEC §5: S may jump at coplanar poses); only boxes with
  // exact-matrix rotations (exact_coplanar) keep the S check.
  if (!exact_coplanar && near_coplanar_pairs(A, B, r, x_rel) > 0) check_s = false;
  const double rv = tv > 0 ? ev / tv : (ev > 0 ? INFINITY : 0);
  const double rs = check_s ? (ts > 0 ? es / ts : (es > 0 ? INFINITY : 0)) : 0;
  if (!check_s) ++st.s_unchecked;
  if (check_s && pcore::norm(se) > 100 * ts) st.max_rel_s = std::max(st.max_rel_s, es / pcore::norm(se));
  char buf[512];
  {
    std::snprintf(buf, sizeof buf,
                  "%s V=%.17g V_ex=%.17g |dS|=%.3e |S_ex|=%.17g q_rel=(%.17g,%.17g,%.17g,%.17g) "
                  "x_rel=(%.17g,%.17g,%.17g)",
                  tag, c.volume, e.volume, es, pcore::norm(se), q_rel.w, q_rel.x, q_rel.y, q_rel.z, x_rel.x, x_rel.y,
                  x_rel.z);
  }
  if (rv > st.max_ratio_v) st.worst_v = buf;
  if (rs > st.max_ratio_s) st.worst_s = buf;
  st.max_ratio_v = std::max(st.max_ratio_v, rv);
  st.max_ratio_s = std::max(st.max_ratio_s, rs);
  if (rv > 1 || rs > 1) {
    ++st.failures;
    if (st.failures <= 5) std::printf("[fuzz] FAIL (err/tol V %.3g S %.3g) %s\n", rv, rs, buf);
  }
}

// ------------------------------------------------------------------------------------------------
// Shapes: the convex built-ins and a crossp piece (a slab off the body origin), at several scales.
struct Library {
  std::vector<Convex> shapes;
  std::vector<std::string> names;
  Library() {
    for (const char* n : {"cube", "ttet", "biluna", "sphenome", "hexp"}) {
      names.push_back(n);
      shapes.push_back(pcore::make_builtin(n, 1.25e-7).piece[0]);
    }
    const pcore::Shape cr = pcore::make_builtin("crossp", 1.25e-7);
    names.push_back("crossp.bar");
    shapes.push_back(cr.piece[0]);
    names.push_back("crossp.arm");
    shapes.push_back(cr.piece[1]);
  }
};

inline Convex scaled(const Convex& c, double s) {
  Convex o = c;
  for (int i = 0; i < o.nv; ++i) o.v[i] = c.v[i] * s;
  for (int f = 0; f < o.nf; ++f) o.d[f] = c.d[f] * s;
  o.centroid = c.centroid * s;
  o.radius = c.radius * s;
  o.volume = c.volume * s * s * s;
  pcore::convex_build_box(o);  // derived from the vertices, like radius
  return o;
}

// Touching distance of B along the unit direction u from A (world poses without translation), by
// bisection on the kernel's volume.
inline double touch_distance(const Convex& A, const Quat& qa, const Convex& B, const Quat& qb, Vec3 u) {
  double lo = 0, hi = A.radius + B.radius;
  pcore::Pose pa{{0, 0, 0}, qa};
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    pcore::Pose pb{u * mid, qb};
    if (pcore::overlap_volume_convex(A, pa, B, pb) > 0) lo = mid;
    else hi = mid;
  }
  return hi;
}

inline void rel(const Quat& qa, const Vec3& xa, const Quat& qb, const Vec3& xb, Quat& q, Vec3& x) {
  pcore::Pose pa{xa, qa}, pb{xb, qb};
  pcore::to_frame_of_a(pa, pb, q, x);
}

// Random shallow (bed-like) and deep pairs.
inline void random_pairs(const Library& L, uint64_t seed, long n, Stats& st) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int ns = static_cast<int>(L.shapes.size());
  for (long i = 0; i < n; ++i) {
    const int ia = static_cast<int>(rng() % ns), ib = static_cast<int>(rng() % ns);
    const double cls = U(rng);
    const double scale = cls < 0.1 ? 1e-6 : cls < 0.2 ? 1e6 : 1.0;
    const Convex A = scaled(L.shapes[ia], scale);
    const Convex B = scaled(L.shapes[ib], scale * std::pow(10.0, 0.3 * (2 * U(rng) - 1)));
    const Quat qa = haar(rng), qb = haar(rng);
    Vec3 u = {U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5};
    u = u * (1.0 / pcore::norm(u));
    const double dt = touch_distance(A, qa, B, qb, u);
    const double m = U(rng);
    double d;
    if (m < 0.7) d = dt - (A.radius + B.radius) * std::pow(10.0, -1.0 - 11.0 * U(rng));  // shallow, log-uniform
    else if (m < 0.8) d = dt * (1.0 + 0.05 * U(rng));                                     // separated
    else d = dt * U(rng);                                                                 // deep
    Quat q;
    Vec3 x;
    rel(qa, {0, 0, 0}, qb, u * d, q, x);
    check_pair(A, B, q, x, true, "random", st);
  }
}

// Adversarial pairs: exact coplanar faces, flips, identical, containment, vertex-on-face, edge-edge,
// near-parallel faces, tiny overlaps 1e-12..1e-3 of the size, at scales 1e-6, 1, 1e6.
inline void adversarial_pairs(const Library& L, uint64_t seed, long n, Stats& st) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const int ns = static_cast<int>(L.shapes.size());
  const Quat exact_q[] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};  // exact matrices
  for (long i = 0; i < n; ++i) {
    const int kind = static_cast<int>(i % 8);
    const double sc = (i / 8) % 3 == 0 ? 1e-6 : (i / 8) % 3 == 1 ? 1.0 : 1e6;
    const int ia = static_cast<int>(rng() % ns), ib = static_cast<int>(rng() % ns);
    const Convex A = scaled(L.shapes[ia], sc);
    const Convex B = scaled(L.shapes[kind == 0 || kind == 1 ? ia : ib], sc);
    const double size = A.radius;
    const double tiny = size * std::pow(10.0, -3.0 - 9.0 * U(rng));  // 1e-12 .. 1e-3 of the size
    Quat q{1, 0, 0, 0};
    Vec3 x{0, 0, 0};
    bool check_s = true;
    switch (kind) {
      case 0: {  // same shape, exact-matrix relative rotation, offset along a face normal of A
        q = exact_q[rng() % 4];
        const int f = static_cast<int>(rng() % A.nf);
        const double sel = U(rng);
        const double depth = sel < 0.3 ? 0.0 : sel < 0.6 ? tiny : size * U(rng);
        x = A.n[f] * (2 * A.d[f] - depth);  // coplanar only for centrally symmetric shapes; else generic
        if (U(rng) < 0.5) {  // lateral shift keeping faces coplanar: along an edge direction of face f
          const int k0 = A.loop_start[f];
          const Vec3 e = A.v[A.loop[k0 + 1]] - A.v[A.loop[k0]];
          x += e * (U(rng) < 0.5 ? 1.0 : std::floor(4 * U(rng)) / 4);
        }
        break;
      }
      case 1: {  // identical bodies at the same pose, or with tiny shifts
        if (U(rng) < 0.5) x = {0, 0, 0};
        else x = Vec3{U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5} * tiny;
        break;
      }
      case 2: {  // containment: B scaled down inside A
        const Convex Bs = scaled(B, 0.05 + 0.2 * U(rng));
        const Quat qr = haar(rng);
        const Vec3 xr = Vec3{U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5} * (0.1 * size);
        check_pair(A, Bs, qr, xr, true, "containment", st);
        check_pair(Bs, A, pcore::conj(qr), pcore::rotate_inv(qr, xr * -1.0), true, "containment-rev", st);
        continue;
      }
      case 3: {  // vertex of B on (or just through) a face of A
        const int f = static_cast<int>(rng() % A.nf);
        q = haar(rng);
        const pcore::Mat3 r = pcore::quat_to_matrix(q);
        double lo = INFINITY;
        for (int j = 0; j < B.nv; ++j) lo = std::min(lo, pcore::dot(A.n[f], pcore::mat_mul(r, B.v[j])));
        const double sel = U(rng);
        const double depth = sel < 0.3 ? 0.0 : tiny;
        x = A.n[f] * (A.d[f] - lo - depth);
        // slide within the face a little, toward its centre
        const Vec3 fc = A.v[A.loop[A.loop_start[f]]];
        x += (fc - A.n[f] * pcore::dot(A.n[f], fc)) * (0.3 * U(rng));
        break;
      }
      case 4: {  // edge-edge crossing (world poses, cubes or random shapes), touching + tiny
        const Quat qa = axis_angle({1, 0, 0}, M_PI / 4 + 1e-3 * (U(rng) - 0.5)),
                   qb = axis_angle({0, 1, 0}, M_PI / 4 + 1e-3 * (U(rng) - 0.5));
        const double dt = touch_distance(A, qa, B, qb, {0, 0, 1});
        rel(qa, {0, 0, 0}, qb, {0, 0, dt - (U(rng) < 0.3 ? 0.0 : tiny)}, q, x);
        break;
      }
      case 5: {  // near-parallel faces: face-face with a small tilt (V asserted, S not: ill-conditioned)
        const int f = static_cast<int>(rng() % A.nf);
        const double ang = std::pow(10.0, -14.0 + 11.0 * U(rng));
        Vec3 ax = pcore::cross(A.n[f], Vec3{U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5});
        q = axis_angle(ax, ang);
        x = A.n[f] * (2 * A.d[f] - tiny);
        check_s = false;  // S is ill-conditioned here (~u R l / angle, seen beyond tol at 1e-4 rad): docs/tools.md
        break;
      }
      case 6: {  // common random rotation of a coplanar pair (world frame): rounding breaks coplanarity
        const Quat qa = haar(rng);
        const int f = static_cast<int>(rng() % A.nf);
        const Vec3 off = pcore::rotate(qa, A.n[f] * (2 * A.d[f] - tiny));
        rel(qa, {0, 0, 0}, qa, off, q, x);
        check_s = false;
        break;
      }
      default: {  // sliver: B's face grazing A's vertex/edge at a random pose, tiny depth
        const Quat qa = haar(rng), qb = haar(rng);
        Vec3 u = {U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5};
        u = u * (1.0 / pcore::norm(u));
        const double dt = touch_distance(A, qa, B, qb, u);
        rel(qa, {0, 0, 0}, qb, u * (dt - tiny), q, x);
        break;
      }
    }
    const bool boxes = (A.nf == 6 && B.nf == 6 && kind == 0);  // cube / crossp pieces, exact matrices
    check_pair(A, B, q, x, check_s, "adversarial", st, boxes);
  }
}

// Runs fn(seed, count, stats) on `threads` threads and merges the statistics.
template <class Fn>
Stats parallel(Fn fn, uint64_t seed, long n, int threads) {
  std::vector<Stats> part(threads);
  std::vector<std::thread> th;
  for (int t = 0; t < threads; ++t)
    th.emplace_back([&, t] { fn(seed * 1000003ull + t, n / threads + (t < n % threads), part[t]); });
  for (auto& x : th) x.join();
  Stats s;
  for (const auto& p : part) s.merge(p);
  return s;
}

}  // namespace fuzz
