// Temporal coherence of touching pairs (overlap_warm.h): along trajectories of bed-like pairs moved by
// steps from far below to far above the cache margins, overlap_pieces_cached with warm caches must
// give exactly the bits of overlap_pieces (no cache), and its separation caches those of the cached
// path without warm caches. The warm path must actually be taken for small motions (else the test
// would pass trivially) and refused for large ones.
#include <cstdio>
#include <string>

#include "test_util.h"
#include "../../bench/narrow_phase/poses.h"

using namespace pt;

namespace {

void expect_same(const PieceContact& a, const PieceContact& b) {
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.l, b.l);
  EXPECT_EQ(a.c.overlap, b.c.overlap);
  EXPECT_EQ(a.c.volume, b.c.volume);
  EXPECT_EQ(vdiff(a.c.centroid, b.c.centroid), 0.0);
  EXPECT_EQ(vdiff(a.c.area_vector, b.c.area_vector), 0.0);
  EXPECT_EQ(a.c.contact_area, b.c.contact_area);
  EXPECT_EQ(vdiff(a.c.normal, b.c.normal), 0.0);
  EXPECT_EQ(vdiff(a.c.moment_a, b.c.moment_a), 0.0);
  EXPECT_EQ(a.c.surface_area, b.c.surface_area);
}

// B's pose moved by a step of length h L (translation) and angle h (rotation) about random axes.
Pose moved(const Pose& p, double h, double L, std::mt19937_64& g) {
  Pose q = p;
  q.x = q.x + random_unit(g) * (h * L);
  q.q = normalise(axis_angle(random_unit(g), h) * q.q);
  return q;
}

}  // namespace

TEST(OverlapWarm, TrajectoriesGiveTheColdBits) {
  const std::vector<std::string> names = {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"};
  constexpr int kP = kMaxPieces * kMaxPieces;
  long evals = 0, warm_hits = 0, warm_small = 0, small = 0, warm_large = 0, large = 0;
  std::mt19937_64 g(20261214);
  for (size_t ia = 0; ia < names.size(); ++ia)
    for (size_t ib = ia; ib < names.size(); ++ib) {
      const Shape A = make_builtin(names[ia], 1.25e-7), B = make_builtin(names[ib], 1.25e-7);
      const double L = std::cbrt(1.25e-7);
      for (const auto& p0 : pcore_bench::make_bed_poses(A, B, 60, 777 + 13 * ia + ib, 0.2)) {
        SeparationCache cw[kP] = {}, cs[kP] = {};
        WarmCache w[kP] = {};
        Pose pb = p0.b;
        // steps per trajectory: settled-bed sizes first, then growing ones (the caches must let go)
        for (const double h : {0.0, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-9, 3e-2, 1e-10}) {
          pb = moved(pb, h, L, g);
          // warm hits, counted by asking the warm path itself on copies of the caches (convex pairs)
          if (A.npieces == 1 && B.npieces == 1) {
            Mat3 r;
            Vec3 x;
            Quat q;
            if (detail::shape_pair_frame(A, p0.a, B, pb, r, x, q)) {
              Contact c;
              int sep = 0;
              const bool hit = detail::overlap_core_warm<true>(A.piece[0], B.piece[0], q, r, x, c, w[0], &sep);
              warm_hits += hit;
              (h <= 1e-8 ? small : large) += (w[0].margin > 0.0);
              if (w[0].margin > 0.0) (h <= 1e-8 ? warm_small : warm_large) += hit;
            }
          }
          PieceContact pw[kP], ps[kP], pn[kP];
          const int nw = overlap_pieces_cached<detail::kPathEdgeFirst, true>(A, p0.a, B, pb, pw, kP, cw, kMaxPieces, w);
          const int ns = overlap_pieces_cached(A, p0.a, B, pb, ps, kP, cs, kMaxPieces);
          const int nn = overlap_pieces(A, p0.a, B, pb, pn, kP);
          ++evals;
          ASSERT_EQ(nw, nn);
          ASSERT_EQ(ns, nn);
          for (int m = 0; m < nn; ++m) {
            expect_same(pw[m], pn[m]);
            expect_same(ps[m], pn[m]);
          }
          for (int m = 0; m < kP; ++m) {
            EXPECT_EQ(cw[m].plane, cs[m].plane);
            EXPECT_EQ(vdiff(cw[m].axis, cs[m].axis), 0.0);
          }
        }
      }
    }
  std::printf("warm caches: %ld evaluations; convex pairs with a cache: warm path taken %ld of %ld for steps "
              "<= 1e-8 L, %ld of %ld for larger ones; %ld hits in all\n",
              evals, warm_small, small, warm_large, large, warm_hits);
  EXPECT_GT(warm_small, 0.9 * small);  // settled-bed motions keep the cache
  EXPECT_GT(small, 500);
  EXPECT_LT(warm_large, large);        // large ones do not
}

// A cache survives its trip through a contact-history slot (doubles) unchanged, and a margin of NaN
// or below zero reads back as "no cache".
TEST(OverlapWarm, CacheDoublesRoundTrip) {
  WarmCache w;
  w.q = Quat{0.5, -0.5, 0.5, 0.5};
  w.t = Vec3{1e-3, -2e-3, 3e-3};
  w.margin = 1.5e-5;
  w.cand_a = 0xFFFFFFFFu;
  w.cand_b = 0x3Fu;
  w.live_a = 0x80000001u;
  w.alive_a = 7u;
  w.alive_b = 0u;
  w.inv_a = 0x00F0F0F0u;
  w.inv_b = 1u;
  double h[kWarmCacheDoubles];
  warm_cache_store(w, h);
  const WarmCache r = warm_cache_load(h);
  EXPECT_EQ(r.q.w, w.q.w);
  EXPECT_EQ(r.q.z, w.q.z);
  EXPECT_EQ(vdiff(r.t, w.t), 0.0);
  EXPECT_EQ(r.margin, w.margin);
  EXPECT_EQ(r.cand_a, w.cand_a);
  EXPECT_EQ(r.cand_b, w.cand_b);
  EXPECT_EQ(r.live_a, w.live_a);
  EXPECT_EQ(r.alive_a, w.alive_a);
  EXPECT_EQ(r.alive_b, w.alive_b);
  EXPECT_EQ(r.inv_a, w.inv_a);
  EXPECT_EQ(r.inv_b, w.inv_b);
  h[7] = std::nan("");
  EXPECT_EQ(warm_cache_load(h).margin, 0.0);
  h[7] = -1.0;
  EXPECT_EQ(warm_cache_load(h).margin, 0.0);
  const double zero[kWarmCacheDoubles] = {};
  EXPECT_EQ(warm_cache_load(zero).margin, 0.0);  // a new contact's zeroed history: no cache
}

// The motion bound covers the true change of every classified distance: for random poses and random
// small motions, each vertex-plane distance moves by less than the bound (checked directly).
TEST(OverlapWarm, MotionBoundCoversTheDistances) {
  const Shape A = make_builtin("sphenome", 1.0), B = make_builtin("hexp", 1.0);
  const Convex &ca = A.piece[0], &cb = B.piece[0];
  std::mt19937_64 g(4242);
  double worst = 0.0;  // max over trials of (largest distance change) / bound
  for (int trial = 0; trial < 2000; ++trial) {
    const Quat q0 = random_quat(g);
    const Vec3 t0 = random_unit(g) * (0.5 * (ca.radius + cb.radius));
    const double h = std::pow(10.0, -8.0 + 7.0 * double(trial % 8) / 7.0);
    const Quat q = normalise(axis_angle(random_unit(g), h) * q0);
    const Vec3 t = t0 + random_unit(g) * h;
    WarmCache w = {};
    w.q = q0;
    w.t = t0;
    const double bound = detail::warm_motion_bound(ca, cb, q, t, w);
    const Mat3 r0 = quat_to_matrix(q0), r = quat_to_matrix(q);
    double dmax = 0.0;
    for (int gg = 0; gg < cb.nf; ++gg) {
      const Vec3 n0 = mat_mul(r0, cb.n[gg]), n1 = mat_mul(r, cb.n[gg]);
      const double d0 = cb.d[gg] + dot(n0, t0), d1 = cb.d[gg] + dot(n1, t);
      for (int i = 0; i < ca.nv; ++i) dmax = std::max(dmax, std::fabs(plane_dist(n1, d1, ca.v[i]) - plane_dist(n0, d0, ca.v[i])));
    }
    for (int f = 0; f < ca.nf; ++f)
      for (int j = 0; j < cb.nv; ++j)
        dmax = std::max(dmax, std::fabs(plane_dist(ca.n[f], ca.d[f], mat_mul(r, cb.v[j]) + t) -
                                         plane_dist(ca.n[f], ca.d[f], mat_mul(r0, cb.v[j]) + t0)));
    ASSERT_LT(dmax, bound) << "trial " << trial << " h " << h;
    worst = std::max(worst, dmax / bound);
  }
  std::printf("largest distance change / motion bound: %.3f\n", worst);
  EXPECT_GT(worst, 0.05);  // the bound is not vacuous
}
