// Convex x convex kernel: SPEC §3 hard cases and properties (no CGAL needed).
#include <algorithm>

#include "test_util.h"

using namespace pt;

namespace {
const double kA = 0.5;  // cube edge (0.125 cm^3)

Contact cc(const Convex& A, const Pose& pa, const Convex& B, const Pose& pb) { return overlap_convex(A, pa, B, pb); }

// V of two axis-aligned equal cubes translated by d: product of overlaps.
double cube_pair_volume(double a, Vec3 d) {
  auto o = [a](double x) { return std::max(0.0, a - std::fabs(x)); };
  return o(d.x) * o(d.y) * o(d.z);
}

std::vector<std::string> poly_names() { return {"cube", "ttet", "biluna", "sphenome", "hexp"}; }
}  // namespace

TEST(Overlap, AlignedCubesFaceToFaceTouching) {
  const Convex c = cube_convex(kA);
  for (Vec3 d : {Vec3{kA, 0, 0}, Vec3{0, -kA, 0}, Vec3{0, 0, kA}, Vec3{kA, 0.1, 0.2}, Vec3{kA, kA, 0}, Vec3{kA, kA, kA}}) {
    const Contact k = cc(c, pose({0, 0, 0}), c, pose(d));
    EXPECT_EQ(k.overlap, 0);
    EXPECT_EQ(k.volume, 0.0);
    EXPECT_TRUE(finite(k));
  }
}

TEST(Overlap, AlignedCubesTranslationAnalytic) {
  const Convex c = cube_convex(kA);
  // tiny overlaps 1e-12 .. 1e-3 of the size and larger, along x (coplanar side faces)
  for (double rel : {1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3, 0.1, 0.5, 0.9}) {
    SCOPED_TRACE(rel);
    const double dx = kA * (1.0 - rel);
    const Contact k = cc(c, pose({0, 0, 0}), c, pose({dx, 0, 0}));
    const double vex = kA * kA * (kA - dx);
    ASSERT_EQ(k.overlap, 1);
    EXPECT_NEAR(k.volume, vex, 1e-12 * vex + 64 * 1.1e-16 * 2 * 0.433 * kA * kA);
    // S: only A's +x face lies strictly inside B; coplanar side faces excluded
    EXPECT_NEAR(k.area_vector.x, kA * kA, 1e-13);
    EXPECT_NEAR(k.area_vector.y, 0.0, 1e-13);
    EXPECT_NEAR(k.area_vector.z, 0.0, 1e-13);
    EXPECT_NEAR(k.normal.x, 1.0, 1e-13);
    EXPECT_NEAR(k.centroid.x, 0.5 * (dx - kA) + 0.5 * kA, 1e-12 * kA);
    EXPECT_NEAR(k.surface_area, kA * kA, 1e-13);
  }
  // general translations (slivers along edges included)
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-kA, kA);
  for (int i = 0; i < 200; ++i) {
    Vec3 d{u(g), u(g), u(g)};
    if (i % 4 == 0) d.x = std::copysign(kA * (1 - 1e-9), d.x);  // sliver
    const double vex = cube_pair_volume(kA, d);
    const Contact k = cc(c, pose({0, 0, 0}), c, pose(d));
    EXPECT_NEAR(k.volume, vex, 1e-12 * vex + 1e-16);
    EXPECT_TRUE(finite(k));
  }
}

TEST(Overlap, CubeOnLargerBox) {
  const Convex c = cube_convex(kA);
  const Convex box = box_convex({-2, -2, -1}, {2, 2, 0});  // top face z = 0
  // resting exactly on top: touching
  Contact k = cc(c, pose({0.3, -0.2, kA / 2}), box, pose({0, 0, 0}));
  EXPECT_EQ(k.overlap, 0);
  EXPECT_TRUE(finite(k));
  // sunk by delta: V = a^2 delta, S = -a^2 z (from the cube into the box)
  for (double delta : {1e-12, 1e-6, 1e-3, 0.1}) {
    k = cc(c, pose({0.3, -0.2, kA / 2 - delta}), box, pose({0, 0, 0}));
    EXPECT_NEAR(k.volume, kA * kA * delta, 1e-11 * kA * kA * delta + 1e-17);
    EXPECT_NEAR(k.area_vector.z, -kA * kA, 1e-12);
    EXPECT_NEAR(k.area_vector.x, 0.0, 1e-12);
    EXPECT_NEAR(k.centroid.z, -kA / 2 + delta / 2, 1e-9 * kA);
  }
  // cube inside the box with the bottom faces coplanar (same orientation): V = cube volume, once
  const Convex box2 = box_convex({-2, -2, 0}, {2, 2, 3});
  k = cc(c, pose({0.1, 0.2, kA / 2}), box2, pose({0, 0, 0}));
  EXPECT_NEAR(k.volume, kA * kA * kA, 1e-15);
  EXPECT_TRUE(finite(k));
  // cube in a corner: three coplanar faces
  k = cc(c, pose({-2 + kA / 2, -2 + kA / 2, kA / 2}), box2, pose({0, 0, 0}));
  EXPECT_NEAR(k.volume, kA * kA * kA, 1e-15);
  // and the same under a rigid motion of the whole scene (rounding breaks exact coplanarity)
  std::mt19937_64 g(3);
  for (int i = 0; i < 50; ++i) {
    const Quat q = random_quat(g);
    const Vec3 x0{0.3, -0.1, 0.7};
    const Pose pc = pose(x0 + rotate(q, Vec3{0.1, 0.2, kA / 2}), q), pb = pose(x0, q);
    k = cc(c, pc, box2, pb);
    EXPECT_NEAR(k.volume, kA * kA * kA, 1e-13);
    k = cc(box2, pb, c, pc);
    EXPECT_NEAR(k.volume, kA * kA * kA, 1e-13);
  }
}

TEST(Overlap, TouchingUnderRigidMotion) {
  // face-to-face touching poses moved rigidly: rounding breaks exact coplanarity; still V = 0
  const Convex c = cube_convex(kA);
  const Convex box = box_convex({-2, -2, -1}, {2, 2, 0});
  std::mt19937_64 g(31);
  for (int i = 0; i < 100; ++i) {
    const Quat q = random_quat(g);
    const Vec3 x0 = random_unit(g) * 2.0;
    const Pose pc = pose(x0 + rotate(q, Vec3{0.3, -0.2, kA / 2}), q), pb = pose(x0, q);
    const Contact k = cc(c, pc, box, pb);
    EXPECT_TRUE(finite(k));
    EXPECT_EQ(k.volume, 0.0) << i;
    const Contact k2 = cc(c, pc, c, pose(x0 + rotate(q, Vec3{0.3, -0.2, kA / 2 + kA}), q));
    EXPECT_EQ(k2.volume, 0.0) << i;
  }
}

TEST(Overlap, EdgeEdgeCrossing) {
  // A rotated 45 deg about x (top edge along x), B rotated 45 deg about y (bottom edge along y):
  // V = 2 delta^3 / 3 for crossing depth delta.
  const Convex c = cube_convex(kA);
  const double h = kA / std::sqrt(2.0);
  for (double delta : {1e-6, 1e-4, 1e-2}) {
    const Pose pa = pose({0, 0, 0}, axis_angle({1, 0, 0}, M_PI / 4));
    const Pose pb = pose({0, 0, 2 * h - delta}, axis_angle({0, 1, 0}, M_PI / 4));
    const Contact k = cc(c, pa, c, pb);
    const double vex = 2.0 * delta * delta * delta / 3.0;
    EXPECT_NEAR(k.volume, vex, 1e-7 * vex + 64 * 1.2e-16 * 0.87 * delta * delta * 4);
    EXPECT_NEAR(k.normal.z, 1.0, 1e-6);
    EXPECT_NEAR(k.contact_area, 2 * delta * delta, 1e-6 * delta * delta + 1e-15);  // projected diamond
    const Contact r = cc(c, pb, c, pa);
    EXPECT_NEAR(r.volume, k.volume, 1e-10 * vex + 64 * 1.11e-16 * 0.87 * k.contact_area);
  }
}

TEST(Overlap, VertexOnFace) {
  // square pyramid with apex exactly at (0,0,0.25) + translation: vertex on the cube's top face
  std::vector<Vec3> v = {{-0.2, -0.2, 0.4}, {0.2, -0.2, 0.4}, {0.2, 0.2, 0.4}, {-0.2, 0.2, 0.4}, {0, 0, 0}};
  const Convex pyr = make_convex_raw(v, convex_hull_faces(v));
  const Convex c = cube_convex(kA);
  Contact k = cc(c, pose({0, 0, 0}), pyr, pose({0.05, -0.1, kA / 2}));
  EXPECT_EQ(k.volume, 0.0);
  EXPECT_TRUE(finite(k));
  // penetration delta: tip pyramid of height delta, base (delta/2)^2 * 4 ... side 0.4*delta/0.4 = delta
  for (double delta : {1e-9, 1e-6, 1e-3}) {
    k = cc(c, pose({0, 0, 0}), pyr, pose({0.05, -0.1, kA / 2 - delta}));
    const double vex = delta * delta * delta / 3.0;  // base (delta)^2, height delta
    EXPECT_NEAR(k.volume, vex, 1e-8 * vex);
    EXPECT_NEAR(k.contact_area, delta * delta, 1e-8 * delta * delta);
    EXPECT_NEAR(k.normal.z, 1.0, 1e-8);
  }
}

TEST(Overlap, ContainmentAndIdentity) {
  std::mt19937_64 g(11);
  const Shape big = make_builtin("sphenome", 1.0), small = make_builtin("cube", 0.001);
  for (int i = 0; i < 20; ++i) {
    const Pose pa = pose({0.1, 0.2, 0.3}, random_quat(g)), pb = pose({0.12, 0.19, 0.31}, random_quat(g));
    const Contact k = cc(big.piece[0], pa, small.piece[0], pb);
    EXPECT_NEAR(k.volume, 0.001, 1e-15);
    EXPECT_LT(k.contact_area, 1e-15);
    EXPECT_LT(vdiff(k.centroid, pb.x - pa.x), 1e-14);
    const Contact r = cc(small.piece[0], pb, big.piece[0], pa);
    EXPECT_NEAR(r.volume, 0.001, 1e-15);
  }
  for (const auto& nm : poly_names()) {
    SCOPED_TRACE(nm);
    const Shape s = make_builtin(nm, 0.125);
    const Pose p = pose({1, 2, 3}, random_quat(g));
    const Contact k = cc(s.piece[0], p, s.piece[0], p);
    EXPECT_NEAR(k.volume, 0.125, 1e-14);
    EXPECT_LT(norm(k.centroid), 1e-14);
    EXPECT_EQ(k.contact_area, 0.0);  // every face coplanar: S = 0
  }
}

TEST(Overlap, NearParallelFaces) {
  // cube tilted by a tiny angle about x through its bottom-face centre, pressed into a box by delta:
  // V = a^2 delta while the whole bottom face is inside.
  const Convex c = cube_convex(kA);
  const Convex box = box_convex({-2, -2, -1}, {2, 2, 0});
  for (double th : {1e-15, 1e-13, 1e-11, 1e-9, 1e-7}) {
    for (double delta : {1e-6, 1e-3}) {
      const Quat q = axis_angle({1, 0, 0}, th);
      const Vec3 x = Vec3{0, 0, -delta} - rotate(q, Vec3{0, 0, -kA / 2});
      const Contact k = cc(c, pose(x, q), box, pose({0, 0, 0}));
      EXPECT_NEAR(k.volume, kA * kA * delta, 1e-9 * kA * kA * delta) << th << " " << delta;
      EXPECT_NEAR(k.contact_area, kA * kA, 1e-9);
    }
  }
}

// hexp flipped about its long axis x (q = (0,1,0,0): y -> -y, z -> -z) and shifted by z0 along its
// prism axis: the hexagons coincide, so the 5 hexagon sides and the 2 vertical pyramid faces of A and
// B are the same planes up to rounding (normals 1e-15 apart, just above the coplanar rule); the
// overlap is the hexagon slab of thickness t - z0 plus the intersection of the two pyramids.
// Regression: the two sides' ill-conditioned lines f ∩ g disagreed, V was 0.8-2 % high.
TEST(Overlap, HexpFlippedNearCoplanarSides) {
  const double vu = 1.5 * std::sqrt(3.0) * 0.25 + 0.25 / std::sqrt(2.0) / 3.0;  // edge 1, t = 1/4, H = 1/sqrt2
  for (double sc : {1.0, 1e-6, 1e6}) {
    const Convex& h = make_builtin("hexp", 0.125 * sc * sc * sc).piece[0];
    const double k = std::cbrt(h.volume / vu), t = 0.25 * k, H = k / std::sqrt(2.0), ahex = 1.5 * std::sqrt(3.0) * k * k;
    for (double f : {1e-9, 0.5, 0.999, 0.99891391787714645, 0.99999998947586299}) {
      for (double sgn : {1.0, -1.0}) {
        const double z0 = f * t, w1 = f;
        const double va = ahex * (t - z0) + H * k * (t * (1 - w1 * w1 * w1) / 3 - z0 * (1 - w1 * w1) / 2);
        const Contact c = overlap_convex_rel(h, h, {0, 1, 0, 0}, {0, 0, sgn * z0});
        // the analytic V for exact vertices; the rounded ones move t by ~u t
        const double tol = 1e-12 * va + 128 * 1.1102230246251565e-16 * h.radius * ahex;
        EXPECT_NEAR(c.volume, va, tol) << sc << " " << f << " " << sgn;
        EXPECT_TRUE(finite(c));
      }
    }
  }
}

TEST(Overlap, ScaleInvariance) {
  std::mt19937_64 g(5);
  for (const auto& nm : poly_names()) {
    const Shape s = make_builtin(nm, 1.0);
    for (int i = 0; i < 10; ++i) {
      const Quat qa = random_quat(g), qb = random_quat(g);
      const Vec3 d = random_unit(g) * (0.9 * s.radius);
      const Contact k1 = cc(s.piece[0], pose({0, 0, 0}, qa), s.piece[0], pose(d, qb));
      for (double sc : {1e-6, 1e6}) {
        Shape t = s;
        scale_to_volume(t, sc * sc * sc);
        const Contact k2 = cc(t.piece[0], pose({0, 0, 0}, qa), t.piece[0], pose(d * sc, qb));
        EXPECT_NEAR(k2.volume / (sc * sc * sc), k1.volume, 1e-12 * 1.0) << nm;
        EXPECT_LT(vdiff(k2.area_vector * (1 / (sc * sc)), k1.area_vector), 1e-12) << nm;
        EXPECT_LT(vdiff(k2.centroid * (1 / sc), k1.centroid), 1e-12) << nm;
        EXPECT_EQ(k2.overlap, k1.overlap);
      }
    }
  }
}

TEST(Overlap, PropertiesRandomPairs) {
  // symmetry, antisymmetry of S, rigid-motion invariance, 0 <= V <= min vol, finite
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(0.3, 1.05);
  const auto names = poly_names();
  for (const auto& na : names)
    for (const auto& nb : names) {
      const Shape A = make_builtin(na, 0.125), B = make_builtin(nb, 0.125);
      for (int i = 0; i < 30; ++i) {
        const Pose pa = pose({0.01, -0.02, 0.03}, random_quat(g));
        const Pose pb = pose(pa.x + random_unit(g) * (u(g) * (A.radius + B.radius) * 0.8), random_quat(g));
        const Contact k = cc(A.piece[0], pa, B.piece[0], pb);
        const Contact r = cc(B.piece[0], pb, A.piece[0], pa);
        ASSERT_TRUE(finite(k) && finite(r));
        EXPECT_GE(k.volume, 0.0);
        EXPECT_LE(k.volume, 0.125 * (1 + 1e-12));
        const double tolv = 1e-10 * k.volume + 64 * 1.11e-16 * (A.radius + B.radius) * (k.contact_area + 1e-3);
        EXPECT_NEAR(r.volume, k.volume, tolv) << na << " " << nb;
        EXPECT_LT(vdiff(r.area_vector, -k.area_vector), 1e-10 * k.contact_area + 1e-14) << na << " " << nb;
        // centroid: same world point
        if (k.volume > 1e-9) {
          EXPECT_LT(vdiff(k.centroid + pa.x, r.centroid + pb.x), 1e-9) << na << " " << nb;
        }
        // rigid motion of the pair
        const Quat qm = random_quat(g);
        const Vec3 xm = random_unit(g) * 3.0;
        const Pose ma = pose(rotate(qm, pa.x) + xm, qm * pa.q), mb = pose(rotate(qm, pb.x) + xm, qm * pb.q);
        const Contact m = cc(A.piece[0], ma, B.piece[0], mb);
        EXPECT_NEAR(m.volume, k.volume, tolv + 1e-13 * k.volume) << na << " " << nb;
        EXPECT_LT(vdiff(m.area_vector, rotate(qm, k.area_vector)), 1e-9 * k.contact_area + 1e-13);
        EXPECT_EQ(overlap_volume_convex(A.piece[0], pa, B.piece[0], pb) > 0.0, k.overlap == 1);
        EXPECT_NEAR(overlap_volume_convex(A.piece[0], pa, B.piece[0], pb), k.volume, 1e-15);
        if (separated_convex(A.piece[0], pa, B.piece[0], pb)) {
          EXPECT_EQ(k.volume, 0.0);
        }
        // M_A consistency: for a convex pair, M_A = int (x - x_A) x n_A; check its frame (world) by the
        // rigid motion
        EXPECT_LT(vdiff(m.moment_a, rotate(qm, k.moment_a)), 1e-9 * (k.contact_area + 1e-12));
      }
    }
}

TEST(Overlap, CentralDifferencesGiveAreaVector) {
  // d V / d x_B = -S (S = S_A = -S_B in generic poses)
  std::mt19937_64 g(9);
  for (const auto& nm : poly_names()) {
    const Shape s = make_builtin(nm, 0.125);
    int checked = 0;
    for (int i = 0; i < 40 && checked < 8; ++i) {
      const Pose pa = pose({0, 0, 0}, random_quat(g));
      const Pose pb = pose(random_unit(g) * (0.7 * s.radius * 2 * 0.6), random_quat(g));
      const Contact k = cc(s.piece[0], pa, s.piece[0], pb);
      if (k.volume < 1e-6) continue;
      ++checked;
      const double h = 1e-6;
      Vec3 grad;
      for (int ax = 0; ax < 3; ++ax) {
        Vec3 e{ax == 0 ? h : 0, ax == 1 ? h : 0, ax == 2 ? h : 0};
        const double vp = overlap_volume_convex(s.piece[0], pa, s.piece[0], pose(pb.x + e, pb.q));
        const double vm = overlap_volume_convex(s.piece[0], pa, s.piece[0], pose(pb.x - e, pb.q));
        (ax == 0 ? grad.x : ax == 1 ? grad.y : grad.z) = (vp - vm) / (2 * h);
      }
      EXPECT_LT(vdiff(grad, -k.area_vector), 1e-6 * k.contact_area + 1e-9) << nm;
    }
    EXPECT_GE(checked, 4) << nm;
  }
}

TEST(Overlap, FaceAndVertexOrderIndependence) {
  std::mt19937_64 g(13);
  for (const auto& nm : poly_names()) {
    const Convex c = make_builtin(nm, 0.125).piece[0];
    // permute vertices, faces and rotate every loop
    std::vector<int> perm(c.nv);
    for (int i = 0; i < c.nv; ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), g);
    std::vector<Vec3> v(c.nv);
    for (int i = 0; i < c.nv; ++i) v[perm[i]] = c.v[i];
    FaceList f;
    for (int k = 0; k < c.nf; ++k) {
      std::vector<int> l;
      for (int j = c.loop_start[k]; j < c.loop_start[k + 1]; ++j) l.push_back(perm[c.loop[j]]);
      std::rotate(l.begin(), l.begin() + (k % l.size()), l.end());
      f.push_back(l);
    }
    std::shuffle(f.begin(), f.end(), g);
    const Convex d = make_convex_raw(v, f);
    for (int i = 0; i < 20; ++i) {
      const Pose pa = pose({0, 0, 0}, random_quat(g));
      const Pose pb = pose(random_unit(g) * (0.9 * c.radius * 2 * 0.8), random_quat(g));
      const Contact k1 = cc(c, pa, c, pb), k2 = cc(d, pa, d, pb);
      EXPECT_NEAR(k1.volume, k2.volume, 1e-14) << nm;
      EXPECT_LT(vdiff(k1.area_vector, k2.area_vector), 1e-13) << nm;
    }
  }
}

TEST(Overlap, ContinuousSweepsNeverNaN) {
  // sweeps through touching, coplanar, edge and vertex contacts: V continuous, all finite
  const Convex c = cube_convex(kA);
  const Shape sph = make_builtin("sphenome", 0.125);
  struct Sweep {
    const Convex* a;
    const Convex* b;
    Quat qa, qb;
    Vec3 x0, x1;
  };
  const Quat q45 = axis_angle({1, 0, 0}, M_PI / 4), q45y = axis_angle({0, 1, 0}, M_PI / 4);
  const Quat qv = axis_angle(cross(Vec3{1, 1, 1}, Vec3{0, 0, -1}), std::acos(-1 / std::sqrt(3.0)));
  const std::vector<Sweep> sweeps = {
      {&c, &c, qid(), qid(), {1.2 * kA, 0.1, 0}, {-0.2 * kA, 0.1, 0}},       // face-face, coplanar sides
      {&c, &c, qid(), qid(), {1.1 * kA, kA, 0.3}, {0.2, kA, 0.3}},           // coplanar sliding
      {&c, &c, q45, q45y, {0, 0, 1.6 * kA}, {0, 0, 0.9 * kA}},               // edge-edge
      {&c, &c, qid(), qv, {0.01, 0.02, 1.5 * kA}, {0.01, 0.02, 0.2}},        // vertex-face
      {&sph.piece[0], &sph.piece[0], qid(), q45, {1.2, 0.01, 0}, {0, 0.01, 0}},
  };
  for (const Sweep& s : sweeps) {
    const int n = 3000;
    double vprev = -1;
    const double step = norm(s.x1 - s.x0) / n;
    for (int i = 0; i <= n; ++i) {
      const Vec3 x = s.x0 + (s.x1 - s.x0) * (double(i) / n);
      const Contact k = cc(*s.a, pose({0, 0, 0}, s.qa), *s.b, pose(x, s.qb));
      ASSERT_TRUE(finite(k)) << i;
      ASSERT_GE(k.volume, 0.0);
      if (vprev >= 0) {
        EXPECT_LE(std::fabs(k.volume - vprev), step * 2.0 * kA * kA * 1.5 + 1e-15) << i;
      }
      vprev = k.volume;
    }
  }
}

TEST(Overlap, RelFrameInterfaceMatchesWorld) {
  std::mt19937_64 g(17);
  const Shape s = make_builtin("biluna", 0.125);
  for (int i = 0; i < 20; ++i) {
    const Pose pa = pose({0.3, 0.1, -0.2}, random_quat(g)), pb = pose(pa.x + random_unit(g) * 0.5, random_quat(g));
    Quat q;
    Vec3 x;
    to_frame_of_a(pa, pb, q, x);
    const Contact r = overlap_convex_rel(s.piece[0], s.piece[0], q, x);
    const Contact w = cc(s.piece[0], pa, s.piece[0], pb);
    EXPECT_NEAR(r.volume, w.volume, 0.0);
    EXPECT_LT(vdiff(rotate(pa.q, r.area_vector), w.area_vector), 1e-15);
    // body_to_a is the transform the kernel uses
    const Vec3 wb = body_to_a(s.piece[0].v[0], q, x);
    EXPECT_LT(vdiff(rotate(pa.q, wb) + pa.x, rotate(pb.q, s.piece[0].v[0]) + pb.x), 1e-14);
  }
}

// A drifting neighbour pair: B at a random direction from A, at u x (R_A + R_B) shrinking by 4 % per
// step, while A spins by 0.02 rad per step (neighbours that come into contact); f(pa, pb, step).
template <class F>
void drifting_pair(std::mt19937_64& g, std::uniform_real_distribution<double>& u, const Shape& A, const Shape& B,
                   F f) {
  Pose pa = pose({0.01, -0.02, 0.03}, random_quat(g));
  const Vec3 dir = random_unit(g);
  const Quat spin = axis_angle(random_unit(g), 0.02);
  for (int step = 0; step < 12; ++step) {
    const double dist = u(g) * (A.radius + B.radius) * (1.0 - 0.04 * step);
    const Pose pb = pose(pa.x + dir * dist, normalise(spin * pa.q));
    f(pa, pb, step);
    pa.q = normalise(spin * pa.q);
  }
}

// The piece entries got[0..n) equal ref's bit for bit (pieces, V, S, centroid).
void expect_same_entries(const PieceContact* got, const PieceContact* ref, int n) {
  for (int m = 0; m < n; ++m) {
    EXPECT_EQ(got[m].k, ref[m].k);
    EXPECT_EQ(got[m].l, ref[m].l);
    EXPECT_EQ(got[m].c.volume, ref[m].c.volume);
    EXPECT_EQ(vdiff(got[m].c.area_vector, ref[m].c.area_vector), 0.0);
    EXPECT_EQ(vdiff(got[m].c.centroid, ref[m].c.centroid), 0.0);
  }
}

TEST(Overlap, SeparationCacheMatchesUncached) {
  // A drifting pair evaluated step after step with one cache: every result equals overlap_convex's
  // bit for bit (hits return exact zeros only where a plane or axis separates), and the cache gets
  // filled for separated pairs.
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(0.5, 1.05);
  const auto names = poly_names();
  int filled = 0, separated = 0;
  for (const auto& na : names)
    for (const auto& nb : names) {
      const Shape A = make_builtin(na, 0.125), B = make_builtin(nb, 0.125);
      for (int i = 0; i < 20; ++i) {
        SeparationCache cache{0, {0.0, 0.0, 0.0}};
        drifting_pair(g, u, A, B, [&](const Pose& pa, const Pose& pb, int) {
          const Contact ref = cc(A.piece[0], pa, B.piece[0], pb);
          const Contact k = overlap_convex_cached(A.piece[0], pa, B.piece[0], pb, cache);
          ASSERT_TRUE(finite(k));
          EXPECT_EQ(k.volume, ref.volume) << na << " " << nb;
          EXPECT_EQ(k.overlap, ref.overlap);
          EXPECT_EQ(vdiff(k.area_vector, ref.area_vector), 0.0);
          if (!ref.overlap) {
            ++separated;
            filled += cache.plane != 0 || norm2(cache.axis) > 0.0;
          }
        });
      }
    }
  EXPECT_GT(filled, separated / 2);
}

TEST(Overlap, PiecesCachedMatchesUncached) {
  // overlap_pieces_cached (one cache per piece pair, as the pair styles keep them in the contact
  // history) gives overlap_pieces' entries bit for bit along a drifting trajectory, for convex,
  // compound (crossp: 3 pieces) and mixed pairs.
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0.5, 1.05);
  int compared = 0, hits = 0;
  for (const char* na : {"cube", "crossp", "hexp"})
    for (const char* nb : {"crossp", "sphenome"}) {
      const Shape A = make_builtin(na, 0.125), B = make_builtin(nb, 0.125);
      for (int i = 0; i < 10; ++i) {
        SeparationCache cache[kMaxPieces * kMaxPieces] = {};
        drifting_pair(g, u, A, B, [&](const Pose& pa, const Pose& pb, int) {
          PieceContact ref[kMaxPieces * kMaxPieces], got[kMaxPieces * kMaxPieces];
          const int nr = overlap_pieces(A, pa, B, pb, ref, kMaxPieces * kMaxPieces);
          const int ng = overlap_pieces_cached(A, pa, B, pb, got, kMaxPieces * kMaxPieces, cache, kMaxPieces);
          ASSERT_EQ(ng, nr) << na << " " << nb;
          expect_same_entries(got, ref, nr);
          ++compared;
          for (int k = 0; k < A.npieces; ++k)
            for (int l = 0; l < B.npieces; ++l) {
              const SeparationCache& c = cache[k * kMaxPieces + l];
              hits += c.plane != 0 || norm2(c.axis) > 0.0;
            }
        });
      }
    }
  EXPECT_EQ(compared, 6 * 10 * 12);
  EXPECT_GT(hits, 0);
}

TEST(Overlap, PiecesSeparatedCachedAgreesWithKernel) {
  // pieces_separated_cached (the Kokkos pair style's screening pass): whenever it says "separated",
  // overlap_pieces_cached returns 0 and leaves the caches exactly as the screen left them; when it
  // says "not shown", it has not touched the caches. Along drifting trajectories (neighbours that come
  // into contact), for convex, compound and sphere pairs; both answers must occur.
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(0.5, 1.1);
  int shown = 0, not_shown = 0;
  const int kP = kMaxPieces * kMaxPieces;
  for (const char* na : {"cube", "crossp", "hexp", "sphere"})
    for (const char* nb : {"crossp", "sphenome", "cube", "sphere"}) {
      const Shape A = make_builtin(na, 0.125), B = make_builtin(nb, 0.125);
      for (int i = 0; i < 10; ++i) {
        SeparationCache cache[kP] = {};
        drifting_pair(g, u, A, B, [&](const Pose& pa, const Pose& pb, int step) {
          SeparationCache screened[kP], full[kP];
          std::copy(cache, cache + kP, screened);
          std::copy(cache, cache + kP, full);
          const bool sep = pieces_separated_cached(A, pa, B, pb, screened, kMaxPieces);
          PieceContact pc[kP];
          const int n = overlap_pieces_cached(A, pa, B, pb, pc, kP, full, kMaxPieces);
          for (int s = 0; s < kP; ++s) {
            const SeparationCache& want = sep ? full[s] : cache[s];
            EXPECT_EQ(screened[s].plane, want.plane) << na << " " << nb << " step " << step;
            EXPECT_EQ(vdiff(screened[s].axis, want.axis), 0.0) << na << " " << nb << " step " << step;
          }
          if (sep) {
            EXPECT_EQ(n, 0) << na << " " << nb << " step " << step;
            ++shown;
          } else {
            ++not_shown;
          }
          std::copy(full, full + kP, cache);
        });
      }
    }
  EXPECT_GT(shown, 100);
  EXPECT_GT(not_shown, 100);
}

TEST(Overlap, BoxTestAgreesWithVertexLoop) {
  // plane_separates<true> (the separation cache's test: the other body's box first) gives the vertex
  // loop's answer for every plane of both bodies, along drifting trajectories and for pairs placed
  // so that a plane passes within a few ulps of a vertex (where only the loop can decide), at scales
  // 1e-6 .. 1e6 (the boxes come from scale_to_volume: a box left at the unscaled size would claim
  // separation for pairs that overlap); and the box decides a fair share of the separated cases.
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> u(0.4, 1.1);
  long planes = 0, separated = 0, by_box = 0;
  for (const double s : {1e-6, 1.0, 1e6}) {
    const double vol = 0.125 * s * s * s;
    for (const char* na : {"cube", "ttet", "sphenome", "hexp", "crossp"})
      for (const char* nb : {"cube", "biluna", "hexp", "crossp"}) {
        const Shape A = make_builtin(na, vol), B = make_builtin(nb, vol);
        for (int k = 0; k < A.npieces; ++k) {
          const Convex& X = A.piece[k];
          EXPECT_GT(X.box.x, 0.0);
          for (int i = 0; i < X.nv; ++i)
            EXPECT_TRUE(std::fabs(X.v[i].x) <= X.box.x && std::fabs(X.v[i].y) <= X.box.y &&
                        std::fabs(X.v[i].z) <= X.box.z);
        }
        const Convex &PA = A.piece[0], &PB = B.piece[B.npieces - 1];
        auto check = [&](const Mat3& r, const Vec3& t) {
          for (int code = -PA.nf; code <= PB.nf; ++code) {
            if (!code) continue;
            const bool loop = detail::plane_separates<false>(PA, PB, r, t, code);
            const bool box = detail::plane_separates<true>(PA, PB, r, t, code);
            ASSERT_EQ(box, loop) << na << " " << nb << " scale " << s << " code " << code;
            ++planes;
            separated += loop;
            if (code > 0) {
              Vec3 n;
              double d;
              detail::plane_to_a(PB, code - 1, r, t, n, d);
              by_box += detail::box_outside(PA.box, n, d, 0.0);
            }
          }
        };
        for (int i = 0; i < 10; ++i)
          drifting_pair(g, u, A, B, [&](const Pose& pa, const Pose& pb, int) {
            Quat q;
            Vec3 t;
            to_frame_of_a(pa, pb, q, t);
            check(quat_to_matrix(q), t);
          });
        // adversarial: B moved along the normal of its plane g so that the plane passes through A's
        // vertex with the smallest distance, then nudged by a few ulps either way
        for (int i = 0; i < 10; ++i) {
          const Mat3 r = quat_to_matrix(random_quat(g));
          Vec3 t = random_unit(g) * (0.9 * (PA.radius + PB.radius));
          const int gpl = int(g() % unsigned(PB.nf));
          Vec3 n;
          double d;
          detail::plane_to_a(PB, gpl, r, t, n, d);
          double dmin = INFINITY;
          for (int v = 0; v < PA.nv; ++v) dmin = std::min(dmin, plane_dist(n, d, PA.v[v]));
          t = t + n * dmin;  // the plane through the nearest vertex (to rounding)
          for (const double e : {-8.0, -1.0, 0.0, 1.0, 8.0}) check(r, t + n * (e * detail::kUnit * (PA.radius + PB.radius)));
        }
      }
  }
  EXPECT_GT(planes, 10000);
  EXPECT_GT(separated, planes / 10);
  EXPECT_GT(by_box, separated / 10);
}

TEST(Overlap, PiecesApartByCacheAgreesWithKernel) {
  // pieces_apart_by_cache (the CPU pair style skips such a neighbour before it loads its warm cache):
  // whenever it says apart, overlap_pieces_cached returns 0 and changes no cache, separation or warm;
  // and overlap_pieces_cached_frame, with the frame made by shape_pair_frame from a given rotation
  // matrix, gives overlap_pieces_cached's entries bit for bit. Drifting trajectories, convex and
  // compound pairs; both answers must occur.
  std::mt19937_64 g(13);
  std::uniform_real_distribution<double> u(0.5, 1.1);
  int apart = 0, not_apart = 0;
  const int kP = kMaxPieces * kMaxPieces;
  for (const char* na : {"cube", "crossp", "hexp"})
    for (const char* nb : {"crossp", "sphenome", "hexp"}) {
      const Shape A = make_builtin(na, 0.125), B = make_builtin(nb, 0.125);
      for (int i = 0; i < 10; ++i) {
        SeparationCache cache[kP] = {};
        WarmCache warm[kP] = {};
        drifting_pair(g, u, A, B, [&](const Pose& pa, const Pose& pb, int step) {
          const Mat3 ra = quat_to_matrix(pa.q);
          ShapePairFrame fr;
          const bool near = shape_pair_frame(A, pa, ra, B, pb, fr);
          const bool skip = near && pieces_apart_by_cache(A, B, fr, cache, kMaxPieces);
          SeparationCache c1[kP], c2[kP];
          WarmCache w1[kP], w2[kP];
          std::copy(cache, cache + kP, c1);
          std::copy(cache, cache + kP, c2);
          std::copy(warm, warm + kP, w1);
          std::copy(warm, warm + kP, w2);
          PieceContact p1[kP], p2[kP];
          const int n1 = overlap_pieces_cached<detail::kPathEdgeFirst, true>(A, pa, B, pb, p1, kP, c1, kMaxPieces, w1);
          const int n2 = near ? overlap_pieces_cached_frame<detail::kPathEdgeFirst, true>(A, pa, B, pb, fr, ra, p2, kP,
                                                                                         c2, kMaxPieces, w2)
                              : 0;
          ASSERT_EQ(n2, n1) << na << " " << nb << " step " << step;
          expect_same_entries(p2, p1, n1);
          if (skip) {
            ++apart;
            EXPECT_EQ(n1, 0) << na << " " << nb << " step " << step;
            for (int s = 0; s < kP; ++s) {
              EXPECT_EQ(c1[s].plane, cache[s].plane);
              EXPECT_EQ(vdiff(c1[s].axis, cache[s].axis), 0.0);
              EXPECT_EQ(w1[s].margin, warm[s].margin);
              EXPECT_EQ(w1[s].inv_a, warm[s].inv_a);
            }
          } else {
            ++not_apart;
          }
          std::copy(c1, c1 + kP, cache);
          std::copy(w1, w1 + kP, warm);
        });
      }
    }
  EXPECT_GT(apart, 50);
  EXPECT_GT(not_apart, 50);
}

TEST(Overlap, EdgeSeparatedNeighboursGiveZero) {
  // The geometry of EdgeEdgeCrossing pulled apart by a gap: no face plane of either cube separates
  // them (only the edge x edge axis z does), so the kernel's exit is "no face of A keeps a polygon and
  // B is not inside A" (overlap.h). V must be exactly 0 for every gap > 0, in both orders and through
  // the SeparationCache, and > 0 once the edges cross. (At gap 0 the rounded 45-degree rotations leave
  // a crossing of ~1e-16 a: V ~ 1e-48 there, a legitimate rounding-level result.)
  const Convex c = cube_convex(kA);
  const double h = kA / std::sqrt(2.0);
  const Pose pa = pose({0.1, -0.2, 0.3}, axis_angle({1, 0, 0}, M_PI / 4));
  {
    const Pose pb = pose(pa.x + Vec3{0, 0, 2 * h}, axis_angle({0, 1, 0}, M_PI / 4));
    EXPECT_LT(cc(c, pa, c, pb).volume, 1e-40);
    EXPECT_LT(cc(c, pb, c, pa).volume, 1e-40);
  }
  for (double gap : {1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 1e-1}) {
    SCOPED_TRACE(gap);
    const Pose pb = pose(pa.x + Vec3{0, 0, 2 * h + gap * kA}, axis_angle({0, 1, 0}, M_PI / 4));
    const Contact k = cc(c, pa, c, pb), r = cc(c, pb, c, pa);
    EXPECT_EQ(k.volume, 0.0);
    EXPECT_EQ(k.overlap, 0);
    EXPECT_EQ(r.volume, 0.0);
    EXPECT_TRUE(finite(k) && finite(r));
    EXPECT_EQ(overlap_volume_convex(c, pa, c, pb), 0.0);
    SeparationCache cache{0, {0.0, 0.0, 0.0}};
    for (int pass = 0; pass < 2; ++pass) EXPECT_EQ(overlap_convex_cached(c, pa, c, pb, cache).volume, 0.0);
  }
  for (double delta : {1e-12, 1e-6}) {
    const Pose pb = pose(pa.x + Vec3{0, 0, 2 * h - delta * kA}, axis_angle({0, 1, 0}, M_PI / 4));
    EXPECT_GT(cc(c, pa, c, pb).volume, 0.0);
    EXPECT_GT(cc(c, pb, c, pa).volume, 0.0);
  }
}

TEST(Overlap, InnerBoxOnOuterFaceFromInside) {
  // B inside A with one face on A's face (same orientation): I = B. Every face of A is then either
  // entirely outside a plane of B or coplanar, so A's side gives no polygon but the coplanar one, and
  // B's faces must be clipped (or not) by all of A's planes. V = vol(B) in both orders.
  const Convex A = box_convex({-1, -1, -1}, {1, 1, 1});
  const Convex B = box_convex({0.5, -0.25, -0.125}, {1, 0.25, 0.125});
  const Convex Bin = box_convex({0.5, -0.25, -0.125}, {0.75, 0.25, 0.125});  // strictly inside
  const double vb = 0.5 * 0.5 * 0.25, vin = 0.25 * 0.5 * 0.25;
  for (const Quat& q : {qid(), axis_angle({1, 2, 3}, 0.7)}) {
    const Pose p = pose({0.3, 0.1, -0.2}, q);
    EXPECT_NEAR(cc(A, p, B, p).volume, vb, 1e-15);
    EXPECT_NEAR(cc(B, p, A, p).volume, vb, 1e-15);
    EXPECT_NEAR(cc(A, p, Bin, p).volume, vin, 1e-15);
    EXPECT_NEAR(cc(Bin, p, A, p).volume, vin, 1e-15);
    EXPECT_TRUE(finite(cc(A, p, B, p)));
  }
}
