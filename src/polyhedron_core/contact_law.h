// polyhedron_core/contact_law.h -- the contact force law of SPEC §1.3/§5 for one contact, given the
// geometry from a kernel (overlap_* / overlap_*_halfspace). Used by the pair style, the walls and
// the /kk styles alike: this is the only place the force formulas are written.
//
// Paper form (eq. 4): F_el = k_v V n, k_eff = k_v A_c.
// Energy form (Feng, Han, Owen 2012): U = k_v V^2 / (2 A_ref), F_el = (k_v/A_ref) V S,
//   elastic torque on A = -(k_v V/A_ref) M_A, k_eff = k_v A_c^2 / A_ref.
// Normal damping c_n = 2 zeta sqrt(k_eff m*) on the normal relative velocity at the overlap centroid c.
// Tangential: incremental spring F_t (history), rotated by the minimal rotation old n -> new n (reset
// when old n . new n <= 0), F_t -= k_t v_t dt, total F_t - c_t v_t capped at mu |F_n|; on slip the
// stored spring is set so that the total equals the cap (as LAMMPS's granular styles do).
// Every force acts at c, except the energy form's elastic torque (from M_A).
#pragma once
#include "polyhedron_core/contact.h"
#include "polyhedron_core/vec.h"

namespace pcore {

// Doubles of tangential history per contact: F_t (force on B, world) and the previous normal.
constexpr int kLawHistory = 6;

// zeta = -ln e / sqrt(pi^2 + ln^2 e); e = 1 gives 0 (no damping).
PCORE_FN double damping_ratio(double e) {
  if (!(e < 1.0)) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(9.869604401089358 + l * l);
}

// k_t / k_eff from Poisson's ratio: 2(1 - nu)/(2 - nu) (SPEC §1.3 default).
PCORE_FN double tangential_ratio_from_poisson(double nu) { return 2.0 * (1.0 - nu) / (2.0 - nu); }

// Poisson's ratio of Table 1, behind the default k_t / k_eff of the pair style and the walls.
constexpr double kDefaultPoisson = 0.32;

// Time-step check of SPEC §5: omega = sqrt(2 k_max / m_min); warn above 0.2/omega, error above 2/omega.
PCORE_FN double contact_omega(double kmax, double mmin) { return std::sqrt(2.0 * kmax / mmin); }
constexpr double kOmegaDtWarn = 0.2;
constexpr double kOmegaDtError = 2.0;

struct LawParams {
  double kv;        // volumetric stiffness k_v (force / length^3)
  double zeta;      // damping ratio, damping_ratio(e)
  double mu;        // Coulomb friction coefficient
  double kt_ratio;  // k_t / k_eff
  int energy;       // 0: paper form; 1: energy-conserving form
  int limit_damping;  // 1: clamp the total normal force at >= 0 (no attraction from damping)
};

// Motion of the two bodies (world axes): d = x_B - x_A, linear and angular velocities.
struct LawBodies {
  Vec3 d;
  Vec3 va, wa;
  Vec3 vb, wb;
  double mstar;  // reduced mass (the particle's mass against a wall)
  double aref;   // A_ref of the energy form: (V_A V_B)^(1/3), or V_A^(2/3) against a wall
};

struct LawResult {
  Vec3 force_b;   // total force on B (A gets -force_b)
  Vec3 torque_a;  // torque on A about x_A
  Vec3 torque_b;  // torque on B about x_B
  double fn;      // normal force on B along n (elastic + damping, after limit_damping)
  double fn_elastic;
  double energy;  // elastic energy (energy form: k_v V^2 / (2 A_ref); paper form: 0, it has none)
  Vec3 ft;        // total tangential force on B
  int slip;       // 1 when the Coulomb cap was reached
  double power_loss;  // -(power of damping + tangential forces on the relative motion at c): the rate
                      // at which they take kinetic energy out (the tangential spring stores some)
};

// Minimal rotation of v taking unit vector a to unit vector b (a . b > -1).
PCORE_FN Vec3 rotate_minimal(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 k = cross(a, b);
  const double c = dot(a, b);
  return v * c + cross(k, v) + k * (dot(k, v) / (1.0 + c));
}

// Effective (linearised) normal stiffness of a contact: k_v A_c (paper) or k_v A_c^2/A_ref (energy).
PCORE_FN double law_stiffness(const LawParams& p, double area, double aref) {
  return p.energy ? p.kv * area * area / aref : p.kv * area;
}

// hist: kLawHistory doubles (zero for a new contact); updated in place. A contact with V = 0 erases
// the history and gives no force. The result for (A, B) equals the negation for (B, A) when the
// history is stored negated (as LAMMPS's fix neigh/history does for the partner).
PCORE_FN LawResult contact_law(const Contact& c, const LawBodies& b, const LawParams& p, double dt,
                               double* hist) {
  LawResult r;
  r.force_b = r.torque_a = r.torque_b = r.ft = Vec3{0.0, 0.0, 0.0};
  r.fn = r.fn_elastic = r.energy = r.power_loss = 0.0;
  r.slip = 0;
  if (!(c.volume > 0.0)) {
    for (int k = 0; k < kLawHistory; ++k) hist[k] = 0.0;
    return r;
  }
  const Vec3 n = c.normal;
  const double area = c.contact_area;
  const Vec3 ra = c.centroid;        // c - x_A
  const Vec3 rb = c.centroid - b.d;  // c - x_B
  const Vec3 vrel = (b.vb + cross(b.wb, rb)) - (b.va + cross(b.wa, ra));
  const double vn = dot(vrel, n);
  const Vec3 vt = vrel - n * vn;

  const double keff = law_stiffness(p, area, b.aref);
  Vec3 f_el;
  if (p.energy) {
    const double s = p.kv * c.volume / b.aref;
    f_el = c.area_vector * s;
    r.fn_elastic = s * area;
    r.energy = 0.5 * p.kv * c.volume * c.volume / b.aref;
  } else {
    r.fn_elastic = p.kv * c.volume;
    f_el = n * r.fn_elastic;
  }
  const double cn = 2.0 * p.zeta * std::sqrt(keff * b.mstar);
  double fn = r.fn_elastic - cn * vn;
  if (p.limit_damping && fn < 0.0) fn = 0.0;
  r.fn = fn;
  const double fdamp_n = fn - r.fn_elastic;  // normal damping actually applied

  // tangential spring with history
  Vec3 ft = {hist[0], hist[1], hist[2]};
  const Vec3 nold = {hist[3], hist[4], hist[5]};
  const double cs = dot(nold, n);
  if (!(cs > 0.0) || area == 0.0) ft = Vec3{0.0, 0.0, 0.0};
  else ft = rotate_minimal(nold, n, ft);
  ft -= n * dot(ft, n);
  const double kt = p.kt_ratio * keff;
  const double ct = 2.0 * p.zeta * std::sqrt(kt * b.mstar);
  ft -= vt * (kt * dt);
  Vec3 ftot = ft - vt * ct;
  const double cap = p.mu * std::fabs(fn);
  const double f2 = dot(ftot, ftot);
  if (f2 > cap * cap) {
    r.slip = 1;
    ftot = f2 > 0.0 ? ftot * (cap / std::sqrt(f2)) : Vec3{0.0, 0.0, 0.0};
    ft = ftot + vt * ct;
  }
  hist[0] = ft.x; hist[1] = ft.y; hist[2] = ft.z;
  hist[3] = n.x; hist[4] = n.y; hist[5] = n.z;

  // forces on B; every part but the energy form's elastic torque acts at c
  const Vec3 f_at_c = n * fdamp_n + ftot;
  r.ft = ftot;
  r.force_b = f_el + f_at_c;
  if (p.energy) {
    const Vec3 tau_a_el = c.moment_a * (-p.kv * c.volume / b.aref);
    r.torque_a = tau_a_el - cross(ra, f_at_c);
    // angular momentum balance: tau_B = -tau_A(el) - d x F_el for the elastic part
    r.torque_b = (tau_a_el * -1.0) - cross(b.d, f_el) + cross(rb, f_at_c);
  } else {
    r.torque_a = cross(ra, r.force_b * -1.0);
    r.torque_b = cross(rb, r.force_b);
  }
  r.power_loss = -(fdamp_n * vn + dot(ftot, vt));
  return r;
}

// One particle pair = the sum of its piece-pair contacts (SPEC §5 "Compounds"): forces, torques and
// energy add; heat and statistics see V = sum V_kl, A_c = sum |S_kl|, c volume-weighted, and the normal
// of sum S_kl. Used by the CPU and Kokkos pair styles alike.
struct PairSum {
  Vec3 force_b, torque_a, torque_b;
  Vec3 area_vector;   // sum S_kl
  Vec3 moment;        // sum V_kl (c_kl - x_A)
  double energy, volume, area, surface_area;
  double power_loss;  // sum of LawResult::power_loss (W)
};

PCORE_FN PairSum pair_sum_zero() {
  PairSum s;
  s.force_b = s.torque_a = s.torque_b = s.area_vector = s.moment = Vec3{0.0, 0.0, 0.0};
  s.energy = s.volume = s.area = s.surface_area = s.power_loss = 0.0;
  return s;
}

PCORE_FN void pair_sum_add(PairSum& s, const Contact& c, const LawResult& r) {
  s.force_b += r.force_b;
  s.torque_a += r.torque_a;
  s.torque_b += r.torque_b;
  s.energy += r.energy;
  s.power_loss += r.power_loss;
  s.volume += c.volume;
  s.area += c.contact_area;
  s.surface_area += c.surface_area;
  s.area_vector += c.area_vector;
  s.moment += c.centroid * c.volume;
}

// Unit normal of the summed area vector, A -> B (zero when it vanishes).
PCORE_FN Vec3 pair_sum_normal(const PairSum& s) {
  const double a = norm(s.area_vector);
  return a > 0.0 ? s.area_vector * (1.0 / a) : Vec3{0.0, 0.0, 0.0};
}

// Volume-weighted centroid relative to x_A.
PCORE_FN Vec3 pair_sum_centroid(const PairSum& s) { return s.moment * (1.0 / s.volume); }

}  // namespace pcore
