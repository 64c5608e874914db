// The edge-based kernel (overlap_edges.h) against the clipping kernel (overlap_core, kPathClipOnly):
// bed-like poses of every built-in polyhedral pair (compound pieces included) and the hard cases of
// test_overlap.cpp. Differences are measured scale-free: vertex positions of I carry rounding errors
// ~u L (L = r_A + r_B) in both kernels, computed differently, so |dV| ~ u L area(dI) and |dS| ~ u L
// perimeter: the bounds are 1e-12 of V + L A, of A + L sqrt(A) (A = the clipper's surface_area), and
// of L (V + L A) / V for the centroid. The plain relative differences are printed too.
#include <algorithm>
#include <cstdio>
#include <string>

#include "test_util.h"
#include "../../bench/narrow_phase/poses.h"

using namespace pt;

namespace {

struct DiffStats {
  long pairs = 0, edge = 0, fallback = 0, nan = 0, flag = 0;
  double v = 0, s = 0, c = 0, m = 0, a = 0;     // scale-free
  double v_rel = 0, s_rel = 0;                  // plain relative (V, |S| > 0 of the clipper)
  void merge(const DiffStats& o) {
    pairs += o.pairs, edge += o.edge, fallback += o.fallback, nan += o.nan, flag += o.flag;
    v = std::max(v, o.v), s = std::max(s, o.s), c = std::max(c, o.c), m = std::max(m, o.m), a = std::max(a, o.a);
    v_rel = std::max(v_rel, o.v_rel), s_rel = std::max(s_rel, o.s_rel);
  }
};

// One piece pair in A's frame (r, x): the edge kernel alone, the clipper alone, and the default path.
void diff_one(const Convex& A, const Convex& B, const Mat3& r, const Vec3& x, DiffStats& st) {
  Contact ce, cc, cd, ve, vc;
  detail::overlap_core<true, detail::kPathEdgeOnly>(A, B, r, x, ce);
  detail::overlap_core<true, detail::kPathClipOnly>(A, B, r, x, cc);
  detail::overlap_core<true>(A, B, r, x, cd);
  detail::overlap_core<false, detail::kPathEdgeOnly>(A, B, r, x, ve);
  detail::overlap_core<false, detail::kPathClipOnly>(A, B, r, x, vc);
  ++st.pairs;
  if (!finite(cd) || !finite(cc)) ++st.nan;
  if (ce.overlap < 0) {
    ++st.fallback;
    EXPECT_EQ(cd.volume, cc.volume);  // the fallback is the clipper, bit for bit
    EXPECT_LT(ve.overlap, 0);
    return;
  }
  ++st.edge;
  if (!finite(ce)) ++st.nan;
  EXPECT_EQ(cd.volume, ce.volume);
  EXPECT_EQ(ve.volume, ce.volume);  // volume-only: the same sums
  if (ce.overlap != cc.overlap) ++st.flag;
  const double L = A.radius + B.radius, ar = cc.surface_area;
  const double sv = cc.volume + L * ar, ss = ar + L * std::sqrt(ar);
  const double dv = std::fabs(ce.volume - cc.volume), ds = vdiff(ce.area_vector, cc.area_vector);
  if (sv > 0) st.v = std::max(st.v, dv / sv);
  else if (dv > 0) st.v = INFINITY;
  if (ss > 0) {
    st.s = std::max(st.s, ds / ss);
    st.m = std::max(st.m, vdiff(ce.moment_a, cc.moment_a) / (L * ss));
    st.a = std::max(st.a, std::fabs(ce.surface_area - cc.surface_area) / ss);
  } else if (ds > 0) {
    st.s = INFINITY;
  }
  // the centroid o + M/V: M and V carry the relative error of V, so |dc| ~ (extent of I) dV / V
  if (cc.overlap && ce.overlap) st.c = std::max(st.c, vdiff(ce.centroid, cc.centroid) / L * (cc.volume / sv));
  if (cc.volume > 0) st.v_rel = std::max(st.v_rel, dv / cc.volume);
  if (cc.contact_area > 1e-3 * ar)
    st.s_rel = std::max(st.s_rel, std::fabs(ce.contact_area - cc.contact_area) / cc.contact_area);
}

void diff_shapes(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, DiffStats& st) {
  Mat3 r;
  Vec3 x;
  if (!detail::shape_pair_frame(A, pa, B, pb, r, x)) return;
  for (int k = 0; k < A.npieces; ++k)
    for (int l = 0; l < B.npieces; ++l) diff_one(A.piece[k], B.piece[l], r, x, st);
}

void print(const char* what, const DiffStats& s) {
  std::printf("%-22s pairs %6ld  edge %6ld  fallback %5.2f %%  max dV %.2e dS %.2e dc %.2e dM %.2e dA %.2e  "
              "rel V %.2e |S| %.2e  flag %ld NaN %ld\n",
              what, s.pairs, s.edge, 100.0 * double(s.fallback) / double(std::max(1L, s.pairs)), s.v, s.s, s.c, s.m,
              s.a, s.v_rel, s.s_rel, s.flag, s.nan);
}

void expect_close(const DiffStats& s) {
  EXPECT_EQ(s.nan, 0);
  EXPECT_LE(s.v, 1e-12);
  EXPECT_LE(s.s, 1e-12);
  EXPECT_LE(s.c, 1e-12);
  EXPECT_LE(s.m, 1e-12);
  EXPECT_LE(s.a, 1e-12);
}

}  // namespace

TEST(OverlapEdges, BedPosesAllPairsMatchClipper) {
  const std::vector<std::string> names = {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"};
  DiffStats all;
  uint64_t k = 0;
  for (size_t ia = 0; ia < names.size(); ++ia)
    for (size_t ib = ia; ib < names.size(); ++ib, ++k) {
      const Shape A = make_builtin(names[ia], 0.125), B = make_builtin(names[ib], 0.125);
      DiffStats st;
      // touching (depth 1e-4..1e-2 L, the bench's set) and neighbours, as bench_narrow_phase seeds them
      for (const auto& p : pcore_bench::make_bed_poses(A, B, 1000, 20261213 + 2 * k, 0.0))
        diff_shapes(A, p.a, B, p.b, st);
      for (const auto& p : pcore_bench::make_bed_poses(A, B, 300, 20261213 + 2 * k + 1, 1.0))
        diff_shapes(A, p.a, B, p.b, st);
      print((names[ia] + " x " + names[ib]).c_str(), st);
      expect_close(st);
      all.merge(st);
    }
  print("all bed pairs", all);
}

// Tiny to deep overlaps (depth 1e-12 .. 0.3 L along a random direction) and scales 1e-6 .. 1e6.
TEST(OverlapEdges, DepthsAndScalesMatchClipper) {
  const std::vector<std::string> names = {"cube", "ttet", "biluna", "sphenome", "hexp", "crossp"};
  pcore_bench::PoseRng rng(77);
  for (double depth : {1e-12, 1e-9, 1e-6, 1e-3, 3e-2, 0.3}) {
    for (double sc : {1e-6, 1.0, 1e6}) {
      DiffStats st;
      for (size_t ia = 0; ia < names.size(); ++ia)
        for (size_t ib = ia; ib < names.size(); ++ib) {
          const double vol = 0.125 * sc * sc * sc;
          const Shape A = make_builtin(names[ia], vol), B = make_builtin(names[ib], vol);
          const double L = std::cbrt(0.5 * (A.volume + B.volume));
          for (int i = 0; i < 40; ++i) {
            const Quat qa = rng.quat(), qb = rng.quat();
            const Vec3 dir = rng.unit();
            const Vec3 xa{L * (rng.uniform() - 0.5), L * (rng.uniform() - 0.5), L * (rng.uniform() - 0.5)};
            const double d0 = pcore_bench::touching_distance(A, qa, B, qb, dir);
            diff_shapes(A, Pose{xa, qa}, B, Pose{xa + dir * (d0 - depth * L), qb}, st);
          }
        }
      char buf[64];
      std::snprintf(buf, sizeof buf, "depth %.0e scale %.0e", depth, sc);
      print(buf, st);
      expect_close(st);
    }
  }
}

// The hard cases of test_overlap.cpp: coplanar and aligned faces, edge x edge, vertex on face,
// containment, identity, slivers, near-parallel faces.
TEST(OverlapEdges, HardCasesMatchClipper) {
  const double a = 0.5, h = a / std::sqrt(2.0);
  const Convex c = cube_convex(a);
  DiffStats st;
  auto run = [&](const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) {
    Mat3 ra, r;
    Vec3 x;
    detail::frame_of_a_m(pa, pb, ra, r, x);
    diff_one(A, B, r, x, st);
    detail::frame_of_a_m(pb, pa, ra, r, x);
    diff_one(B, A, r, x, st);
  };
  // aligned cubes: touching, coplanar sides, tiny to deep overlaps, slivers
  for (double rel : {0.0, 1e-12, 1e-8, 1e-4, 0.1, 0.5}) run(c, pose({0, 0, 0}), c, pose({a * (1 - rel), 0, 0}));
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-a, a);
  for (int i = 0; i < 200; ++i) {
    Vec3 d{u(g), u(g), u(g)};
    if (i % 4 == 0) d.x = std::copysign(a * (1 - 1e-9), d.x);
    run(c, pose({0, 0, 0}), c, pose(d));
  }
  // edge x edge crossing
  for (double delta : {1e-12, 1e-6, 1e-4, 1e-2})
    run(c, pose({0, 0, 0}, axis_angle({1, 0, 0}, M_PI / 4)), c,
        pose({0, 0, 2 * h - delta}, axis_angle({0, 1, 0}, M_PI / 4)));
  // vertex on face
  std::vector<Vec3> v = {{-0.2, -0.2, 0.4}, {0.2, -0.2, 0.4}, {0.2, 0.2, 0.4}, {-0.2, 0.2, 0.4}, {0, 0, 0}};
  const Convex pyr = make_convex_raw(v, convex_hull_faces(v));
  for (double delta : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) run(c, pose({0, 0, 0}), pyr, pose({0.05, -0.1, a / 2 - delta}));
  // containment and identity
  const Shape big = make_builtin("sphenome", 1.0), small = make_builtin("cube", 0.001);
  for (int i = 0; i < 20; ++i)
    run(big.piece[0], pose({0.1, 0.2, 0.3}, random_quat(g)), small.piece[0], pose({0.12, 0.19, 0.31}, random_quat(g)));
  for (const char* nm : {"cube", "ttet", "biluna", "sphenome", "hexp"}) {
    const Shape s = make_builtin(nm, 0.125);
    const Pose p = pose({1, 2, 3}, random_quat(g));
    run(s.piece[0], p, s.piece[0], p);
    // nearly identical poses (tiny rotation and shift)
    run(s.piece[0], p, s.piece[0], pose(p.x + Vec3{1e-9, -2e-9, 3e-9}, normalise(p.q * axis_angle({1, 1, 0}, 1e-7))));
  }
  // near-parallel faces at tiny angles
  const Convex box = box_convex({-2, -2, -1}, {2, 2, 0});
  for (double th : {1e-15, 1e-11, 1e-7, 1e-4})
    for (double delta : {1e-6, 1e-3}) {
      const Quat q = axis_angle({1, 0, 0}, th);
      run(c, pose(Vec3{0, 0, -delta} - rotate(q, Vec3{0, 0, -a / 2}), q), box, pose({0, 0, 0}));
    }
  // exact-matrix flips (180 degrees about the axes) of a shape onto itself, offset along a face normal
  // and sideways: long slivers along coincident edge lines. Regression: fanned from the global origin o,
  // 2000 R-long slivers lost all digits of their far faces' areas (1e5 x V); now fanned per face.
  for (const char* nm : {"cube", "ttet", "biluna", "sphenome", "hexp"}) {
    for (double sc : {1e-6, 1.0, 1e6}) {
      const Shape s = make_builtin(nm, 0.125 * sc * sc * sc);
      const Convex& X = s.piece[0];
      for (const Quat& q : {Quat{0, 1, 0, 0}, Quat{0, 0, 1, 0}, Quat{0, 0, 0, 1}})
        for (int f = 0; f < X.nf; ++f)
          for (double depth : {1e-12, 1e-6, 1e-2}) {
            const Vec3 e = X.v[X.loop[X.loop_start[f] + 1]] - X.v[X.loop[X.loop_start[f]]];
            const Vec3 x = X.n[f] * (2 * X.d[f] - depth * X.radius) + e * 0.37;
            Mat3 r = quat_to_matrix(q);
            diff_one(X, X, r, x, st);
          }
    }
  }
  print("hard cases", st);
  expect_close(st);
}

// The entry points of the split GPU pair kernel: overlap_convex_edge_only (world frame) and
// overlap_pieces_cached<kPathEdgeOnly> give the default path's result bit for bit, caches included,
// or -1 (deferred) where the default path would clip; aligned coplanar cubes are deferred.
TEST(OverlapEdges, EdgeOnlyEntryPointsMatchDefaultOrDefer) {
  const std::vector<std::string> names = {"cube", "sphenome", "hexp", "crossp"};
  long taken = 0, deferred = 0;
  for (size_t ia = 0; ia < names.size(); ++ia)
    for (size_t ib = ia; ib < names.size(); ++ib) {
      const Shape A = make_builtin(names[ia], 0.125), B = make_builtin(names[ib], 0.125);
      for (const double frac : {0.0, 0.5})
        for (const auto& p : pcore_bench::make_bed_poses(A, B, 300, 99 + ia * 7 + ib, frac)) {
          if (A.npieces == 1 && B.npieces == 1) {
            const Contact e = overlap_convex_edge_only(A.piece[0], p.a, B.piece[0], p.b);
            const Contact d = overlap_convex(A.piece[0], p.a, B.piece[0], p.b);
            if (e.overlap >= 0) {
              EXPECT_EQ(e.overlap, d.overlap);
              EXPECT_EQ(e.volume, d.volume);
              EXPECT_EQ(vdiff(e.area_vector, d.area_vector), 0.0);
              EXPECT_EQ(vdiff(e.centroid, d.centroid), 0.0);
              EXPECT_EQ(vdiff(e.moment_a, d.moment_a), 0.0);
            }
          }
          constexpr int kP = kMaxPieces * kMaxPieces;
          SeparationCache ce[kP] = {}, cd[kP] = {};
          PieceContact pe[kP], pd[kP];
          const int ne = overlap_pieces_cached<detail::kPathEdgeOnly>(A, p.a, B, p.b, pe, kP, ce, kMaxPieces);
          const int nd = overlap_pieces_cached(A, p.a, B, p.b, pd, kP, cd, kMaxPieces);
          if (ne < 0) {
            ++deferred;
            continue;
          }
          ++taken;
          ASSERT_EQ(ne, nd);
          for (int m = 0; m < nd; ++m) {
            EXPECT_EQ(pe[m].k, pd[m].k);
            EXPECT_EQ(pe[m].l, pd[m].l);
            EXPECT_EQ(pe[m].c.volume, pd[m].c.volume);
            EXPECT_EQ(vdiff(pe[m].c.area_vector, pd[m].c.area_vector), 0.0);
          }
          for (int m = 0; m < kP; ++m) {
            EXPECT_EQ(ce[m].plane, cd[m].plane);
            EXPECT_EQ(vdiff(ce[m].axis, cd[m].axis), 0.0);
          }
        }
    }
  std::printf("edge-only entry points: %ld pairs taken, %ld deferred\n", taken, deferred);
  EXPECT_GT(taken, 1000);
  // aligned cubes with coplanar sides: not in general position, deferred
  const Shape c = make_builtin("cube", 0.125);
  const double a = std::cbrt(0.125);
  EXPECT_LT(overlap_convex_edge_only(c.piece[0], pose({0, 0, 0}), c.piece[0], pose({0.9 * a, 0, 0})).overlap, 0);
  EXPECT_EQ(overlap_convex(c.piece[0], pose({0, 0, 0}), c.piece[0], pose({0.9 * a, 0, 0})).overlap, 1);
}
