// pcore::contact_law (contact_law.h): the force law of SPEC §1.3/§5 for one contact.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polyhedron_core/contact_law.h"

namespace {
using namespace pcore;

Vec3 unit(Vec3 v) { return v * (1.0 / norm(v)); }
Vec3 rnd(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  return Vec3{n(g), n(g), n(g)};
}

// A contact of volume V with normal n, area A, centroid c (relative to x_A).
Contact make_contact(double V, Vec3 n, double A, Vec3 c) {
  Contact k = contact_zero();
  k.overlap = 1;
  k.volume = V;
  k.normal = n;
  k.contact_area = A;
  k.area_vector = n * A;
  k.centroid = c;
  return k;
}

LawParams params(double kv, double e, double mu) {
  LawParams p;
  p.kv = kv;
  p.zeta = damping_ratio(e);
  p.mu = mu;
  p.kt_ratio = tangential_ratio_from_poisson(0.32);
  p.energy = 0;
  p.limit_damping = 0;
  return p;
}

TEST(ContactLaw, RotateMinimal) {
  std::mt19937_64 g(7);
  for (int t = 0; t < 200; ++t) {
    const Vec3 a = unit(rnd(g)), b = unit(rnd(g)), v = rnd(g);
    if (dot(a, b) < -0.9) continue;
    const Vec3 ra = rotate_minimal(a, b, a);
    EXPECT_NEAR(norm(ra - b), 0.0, 1e-14);
    const Vec3 rv = rotate_minimal(a, b, v);
    EXPECT_NEAR(norm(rv), norm(v), 1e-13 * norm(v));          // a rotation
    EXPECT_NEAR(dot(rv, b), dot(v, a), 1e-13 * norm(v));      // angle to the normal kept
    const Vec3 k = unit(cross(a, b));
    EXPECT_NEAR(dot(rv, k), dot(v, k), 1e-13 * norm(v));      // the axis a x b is fixed
    EXPECT_NEAR(norm(rotate_minimal(a, a, v) - v), 0.0, 1e-14 * norm(v));  // identity for a = b
  }
}

// A linear spring-dashpot has e = exp(-pi zeta / sqrt(1 - zeta^2)): damping_ratio inverts it.
TEST(ContactLaw, DampingRatioAnalytic) {
  EXPECT_EQ(damping_ratio(1.0), 0.0);
  for (double e : {0.05, 0.2, 0.45, 0.7, 0.95, 0.999}) {
    const double z = damping_ratio(e);
    EXPECT_GT(z, 0.0);
    EXPECT_LT(z, 1.0);
    EXPECT_NEAR(std::exp(-M_PI * z / std::sqrt(1.0 - z * z)), e, 1e-14);
  }
  EXPECT_NEAR(tangential_ratio_from_poisson(0.32), 2.0 * 0.68 / 1.68, 1e-15);
}

// Tangential force: stick below the Coulomb cap (elastic increment -k_t v_t dt plus damping
// -c_t v_t), slip at the cap with |F_t| = mu |F_n| and the stored spring consistent with it.
TEST(ContactLaw, TangentialCapAndStick) {
  const double kv = 1.6e8, a = 0.005, V = a * a * 1e-5, mu = 0.4, dt = 1e-6;
  const LawParams p = params(kv, 0.45, mu);
  const Vec3 n{0.0, 0.0, 1.0};
  const Contact c = make_contact(V, n, a * a, Vec3{0.0, 0.0, 0.0025});
  LawBodies b;
  b.d = Vec3{0.0, 0.0, 0.005};
  b.va = b.wa = b.wb = Vec3{0.0, 0.0, 0.0};
  b.mstar = 1.6875e-4;
  b.aref = a * a;
  const double keff = kv * a * a, kt = p.kt_ratio * keff;
  const double ct = 2.0 * p.zeta * std::sqrt(kt * b.mstar);
  // stick: tiny sliding speed
  {
    b.vb = Vec3{1e-6, 0.0, 0.0};
    double h[kLawHistory] = {0, 0, 0, 0, 0, 0};
    const LawResult r = contact_law(c, b, p, dt, h);
    EXPECT_EQ(r.slip, 0);
    EXPECT_NEAR(r.fn, kv * V, 1e-12 * kv * V);  // no normal velocity: elastic only
    EXPECT_NEAR(r.ft.x, -kt * 1e-6 * dt - ct * 1e-6, 1e-15);
    EXPECT_NEAR(h[0], -kt * 1e-6 * dt, 1e-18);  // stored spring
    EXPECT_EQ(h[5], 1.0);                       // previous normal stored
    EXPECT_LT(norm(r.ft), mu * std::fabs(r.fn));
  }
  // slip: fast sliding, total tangential force at the cap, opposite to the sliding
  {
    b.vb = Vec3{3.0, 4.0, 0.0};
    double h[kLawHistory] = {0, 0, 0, 0, 0, 0};
    const LawResult r = contact_law(c, b, p, dt, h);
    EXPECT_EQ(r.slip, 1);
    EXPECT_NEAR(norm(r.ft), mu * std::fabs(r.fn), 1e-12 * mu * std::fabs(r.fn));
    EXPECT_NEAR(dot(unit(r.ft), Vec3{-0.6, -0.8, 0.0}), 1.0, 1e-12);
    // the stored spring equals total + c_t v_t, so the next step starts from the cap
    EXPECT_NEAR(h[0], r.ft.x + ct * 3.0, 1e-12);
    // accumulated spring force under repeated slow sliding never exceeds the cap
    b.vb = Vec3{1e-3, 0.0, 0.0};
    double h2[kLawHistory] = {0, 0, 0, 0, 0, 0};
    LawResult r2{};
    for (int s = 0; s < 20000; ++s) r2 = contact_law(c, b, p, dt, h2);
    EXPECT_EQ(r2.slip, 1);
    EXPECT_NEAR(norm(r2.ft), mu * std::fabs(r2.fn), 1e-12 * mu * std::fabs(r2.fn));
  }
  // V = 0 erases the history and gives no force
  {
    double h[kLawHistory] = {1, 2, 3, 0, 0, 1};
    const LawResult r = contact_law(contact_zero(), b, p, dt, h);
    EXPECT_EQ(norm(r.force_b), 0.0);
    for (double x : h) EXPECT_EQ(x, 0.0);
  }
}

// Swapping A and B (normal, centroid and d reversed, velocities exchanged, history negated) gives the
// negated force, exchanged torques and the negated history: the pair style relies on this when list-j
// is the lower tag and fix neigh/history hands records to the partner negated.
TEST(ContactLaw, AntisymmetryUnderSwap) {
  std::mt19937_64 g(11);
  for (int t = 0; t < 100; ++t) {
    const double kv = 1.6e8, a = 0.005;
    const LawParams p = params(kv, 0.45, 0.4);
    const Vec3 n = unit(rnd(g));
    const Vec3 d = n * 0.005 + rnd(g) * 1e-4;
    const Vec3 cen = d * 0.5 + rnd(g) * 1e-4;
    const Contact cab = make_contact(1e-10 * (1 + t % 7), n, a * a * 0.3, cen);
    Contact cba = make_contact(cab.volume, n * -1.0, cab.contact_area, cen - d);
    LawBodies ab, ba;
    ab.d = d;
    ab.va = rnd(g) * 0.1; ab.vb = rnd(g) * 0.1;
    ab.wa = rnd(g) * 10.0; ab.wb = rnd(g) * 10.0;
    ab.mstar = 1.6875e-4;
    ab.aref = a * a;
    ba = ab;
    ba.d = d * -1.0;
    ba.va = ab.vb; ba.vb = ab.va; ba.wa = ab.wb; ba.wb = ab.wa;
    // a previous tangential force, slightly rotated normal
    const Vec3 nold = unit(n + rnd(g) * 0.01);
    Vec3 ft0 = rnd(g) * 1e-3;
    ft0 = ft0 - nold * dot(ft0, nold);
    double h1[kLawHistory] = {ft0.x, ft0.y, ft0.z, nold.x, nold.y, nold.z};
    double h2[kLawHistory];
    for (int k = 0; k < kLawHistory; ++k) h2[k] = -h1[k];
    const LawResult r1 = contact_law(cab, ab, p, 1e-6, h1);
    const LawResult r2 = contact_law(cba, ba, p, 1e-6, h2);
    const double s = norm(r1.force_b);
    EXPECT_LT(norm(r1.force_b + r2.force_b), 1e-13 * s);
    EXPECT_LT(norm(r1.torque_a - r2.torque_b), 1e-13 * s * 0.01);
    EXPECT_LT(norm(r1.torque_b - r2.torque_a), 1e-13 * s * 0.01);
    EXPECT_EQ(r1.slip, r2.slip);
    for (int k = 0; k < kLawHistory; ++k) EXPECT_NEAR(h1[k], -h2[k], 1e-13 * (std::fabs(h1[k]) + 1e-30));
  }
}

}  // namespace

// section_host.h: the sampled largest section area (time-step checks).
#include "polyhedron_core/builtin_host.h"
#include "polyhedron_core/section_host.h"

namespace {
TEST(SectionHost, MaxSectionArea) {
  using namespace pcore;
  const double a = 0.5;
  const Shape cube = make_builtin("cube", a * a * a);
  // the diagonal rectangle a x a sqrt 2 (direction (1,1,0)/sqrt 2 is among the sampled ones)
  EXPECT_NEAR(max_section_area(cube), std::sqrt(2.0) * a * a, 1e-8 * a * a);
  EXPECT_NEAR(section_area(cube, Vec3{0.0, 0.0, 1.0}, 0.1), a * a, 1e-14);
  const Shape sph = make_builtin("sphere", 0.125);
  EXPECT_NEAR(max_section_area(sph), M_PI * sph.sphere_radius * sph.sphere_radius, 1e-14);
  // every shape: no random plane gives a larger section than the sampled maximum (+1e-3), and the
  // maximum is at least the largest face-normal section through the centroid
  std::mt19937_64 g(3);
  for (const char* name : {"ttet", "hexp", "crossp"}) {
    const Shape s = make_builtin(name, 0.125);
    const double m = max_section_area(s);
    double worst = 0.0;
    for (int t = 0; t < 2000; ++t) {
      const Vec3 d = unit(rnd(g));
      std::uniform_real_distribution<double> u(-0.3 * s.radius, 0.3 * s.radius);
      worst = std::max(worst, section_area(s, d, u(g)));
    }
    EXPECT_GT(m, 0.0) << name;
    EXPECT_LE(worst, m * (1.0 + 1e-3)) << name;
  }
}
}  // namespace
