// polyhedron_core/rigid.h -- free rigid-body rotation step, NO_SQUISH (Miller, Eleftheriou, Pattnaik,
// Ndirango, Newns, Martyna, J. Chem. Phys. 116 (2002) 8649), as LAMMPS fix rigid/nve uses it
// (MathExtra::no_squish_rotate), on plain doubles so host fixes and Kokkos kernels call the same code.
//
// State: q (w,x,y,z) rotates the body (principal) frame to the world; L = angular momentum in the
// WORLD frame; I = principal moments (body frame). The conjugate quaternion momentum is
// p = 2 S(q) (0, L_body), L_body = R(q)^T L. A velocity-Verlet step of a rigid body is
//     L += dt/2 * torque;  rigid_free_rotate(q, L, I, dt);  ...forces...;  L += dt/2 * torque
// (a half kick on p by the body-frame torque equals a half kick on the world-frame L by the torque).
// rigid_free_rotate is the symmetric Strang splitting R3(dt/2) R2(dt/2) R1(dt) R2(dt/2) R3(dt/2) of the
// free rotor; each sub-step is the exact flow of T_k = L_k^2/(2 I_k), so the world-frame L is conserved
// to round-off, |q| = 1 is kept (renormalised after the step), and the kinetic energy error is O(dt^2)
// and bounded.
#pragma once
#include <cmath>

#include "polyhedron_core/config.h"
#include "polyhedron_core/vec.h"

namespace pcore {

// One NO_SQUISH sub-step about body axis k (1, 2, 3) for time dt; p and q are 4-vectors.
// Identical arithmetic to LAMMPS MathExtra::no_squish_rotate.
PCORE_FN void no_squish_rotate(int k, double* p, double* q, const double* inertia, double dt) {
  double kp[4], kq[4];
  if (k == 1) {
    kq[0] = -q[1]; kp[0] = -p[1];
    kq[1] = q[0];  kp[1] = p[0];
    kq[2] = q[3];  kp[2] = p[3];
    kq[3] = -q[2]; kp[3] = -p[2];
  } else if (k == 2) {
    kq[0] = -q[2]; kp[0] = -p[2];
    kq[1] = -q[3]; kp[1] = -p[3];
    kq[2] = q[0];  kp[2] = p[0];
    kq[3] = q[1];  kp[3] = p[1];
  } else {
    kq[0] = -q[3]; kp[0] = -p[3];
    kq[1] = q[2];  kp[1] = p[2];
    kq[2] = -q[1]; kp[2] = -p[1];
    kq[3] = q[0];  kp[3] = p[0];
  }
  double phi = p[0] * kq[0] + p[1] * kq[1] + p[2] * kq[2] + p[3] * kq[3];
  if (inertia[k - 1] == 0.0) phi = 0.0;
  else phi /= 4.0 * inertia[k - 1];
  const double c = std::cos(dt * phi), s = std::sin(dt * phi);
  for (int i = 0; i < 4; ++i) {
    const double pi = c * p[i] + s * kp[i], qi = c * q[i] + s * kq[i];
    p[i] = pi;
    q[i] = qi;
  }
}

// The fix's per-atom arrays are plain doubles; the rotation itself is vec.h's (one formula for R(q)).
// World-frame vector -> body frame: R(q)^T v.
PCORE_FN void rigid_world_to_body(const double* q, const double* v, double* b) {
  const Vec3 r = rotate_inv(Quat{q[0], q[1], q[2], q[3]}, Vec3{v[0], v[1], v[2]});
  b[0] = r.x; b[1] = r.y; b[2] = r.z;
}

// Body-frame vector -> world frame: R(q) b.
PCORE_FN void rigid_body_to_world(const double* q, const double* b, double* v) {
  const Vec3 r = rotate(Quat{q[0], q[1], q[2], q[3]}, Vec3{b[0], b[1], b[2]});
  v[0] = r.x; v[1] = r.y; v[2] = r.z;
}

// Free rotation of one rigid body over dt (NO_SQUISH, symmetric splitting). q (4) and L (3, world
// frame) are updated in place; inertia = principal moments (3, body frame); a zero moment freezes that
// sub-rotation (as in LAMMPS).
PCORE_FN void rigid_free_rotate(double* q, double* L, const double* inertia, double dt) {
  double lb[3];
  rigid_world_to_body(q, L, lb);
  // p = 2 S(q) (0, L_body)  (LAMMPS MathExtra::quatvec, times 2)
  double p[4] = {2.0 * (-q[1] * lb[0] - q[2] * lb[1] - q[3] * lb[2]),
                 2.0 * (q[0] * lb[0] + q[2] * lb[2] - q[3] * lb[1]),
                 2.0 * (q[0] * lb[1] + q[3] * lb[0] - q[1] * lb[2]),
                 2.0 * (q[0] * lb[2] + q[1] * lb[1] - q[2] * lb[0])};
  const double h = 0.5 * dt;
  no_squish_rotate(3, p, q, inertia, h);
  no_squish_rotate(2, p, q, inertia, h);
  no_squish_rotate(1, p, q, inertia, dt);
  no_squish_rotate(2, p, q, inertia, h);
  no_squish_rotate(3, p, q, inertia, h);
  const double inv = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) q[i] *= inv;
  // L_body = 1/2 S(q)^T p  (LAMMPS MathExtra::invquatvec, times 1/2), then back to the world frame
  lb[0] = 0.5 * (-q[1] * p[0] + q[0] * p[1] + q[3] * p[2] - q[2] * p[3]);
  lb[1] = 0.5 * (-q[2] * p[0] - q[3] * p[1] + q[0] * p[2] + q[1] * p[3]);
  lb[2] = 0.5 * (-q[3] * p[0] + q[2] * p[1] - q[1] * p[2] + q[0] * p[3]);
  rigid_body_to_world(q, lb, L);
}

// Velocity-Verlet half kick of one rigid body: v += dtf/m f, L += dtf torque (world frame), with
// dtf = dt/2 * ftm2v. Host fixes and Kokkos kernels (fix nve/polyhedron and /kk) both call this.
PCORE_FN void rigid_half_kick(double dtf, double mass, double* v, const double* f, double* L,
                              const double* torque) {
  const double dtfm = dtf / mass;
  for (int k = 0; k < 3; ++k) {
    v[k] += dtfm * f[k];
    L[k] += dtf * torque[k];
  }
}

// Drift of the centre of mass: x += dtv v.
PCORE_FN void rigid_drift(double dtv, double* x, const double* v) {
  for (int k = 0; k < 3; ++k) x[k] += dtv * v[k];
}

// Body-frame angular velocity and rotational kinetic energy of (q, L, I).
PCORE_FN void rigid_omega_body(const double* q, const double* L, const double* inertia, double* w) {
  double lb[3];
  rigid_world_to_body(q, L, lb);
  for (int k = 0; k < 3; ++k) w[k] = inertia[k] == 0.0 ? 0.0 : lb[k] / inertia[k];
}
// World angular velocity omega = R(q) I^-1 R(q)^T L (L world, I principal moments).
PCORE_FN void rigid_omega_world(const double* q, const double* L, const double* inertia, double* w) {
  double wb[3];
  rigid_omega_body(q, L, inertia, wb);
  rigid_body_to_world(q, wb, w);
}

PCORE_FN double rigid_kinetic_energy(const double* q, const double* L, const double* inertia) {
  double lb[3];
  rigid_world_to_body(q, L, lb);
  double e = 0.0;
  for (int k = 0; k < 3; ++k)
    if (inertia[k] != 0.0) e += 0.5 * lb[k] * lb[k] / inertia[k];
  return e;
}

}  // namespace pcore
